// Ctrl-C in Python during a long C++ call that runs with the GIL released (a simulation, a
// sweep, a video): the loop asks stopRequested() once per sample or frame; on the thread that
// made the call, at most every 50 ms, that takes the GIL and runs Python's signal handlers
// (PyErr_CheckSignals). When a handler raises (KeyboardInterrupt), the loop stops as the
// CLI's does on SIGINT (the outputs so far complete, the summary 'interrupted'), and
// rethrowIfRaised() then raises that exception in Python. Only the main thread runs Python's
// signal handlers: a call from another thread is not interrupted, as in Python itself.
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "study/run_control.hpp"

namespace buoysim::python {

class PythonInterrupt {
 public:
  PythonInterrupt();
  // Thread-safe; the other threads of a pool only read the flag.
  bool stopRequested();
  // Call with the GIL held, after the work returned.
  void rethrowIfRaised() const;
  // stopRequested for study's runs (as the step's stop and as the look), with this sink.
  study::RunControl runControl(study::ProgressSink* progress);

 private:
  std::thread::id caller_;
  std::chrono::steady_clock::time_point lastCheck_;
  std::atomic<bool> stopped_{false};
  std::exception_ptr raised_;
};

}  // namespace buoysim::python
