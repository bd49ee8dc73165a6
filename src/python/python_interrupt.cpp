#include "python/python_interrupt.hpp"

#include <pybind11/pybind11.h>

namespace buoysim::python {

namespace {
constexpr auto kCheckInterval = std::chrono::milliseconds(50);
}

PythonInterrupt::PythonInterrupt()
    : caller_(std::this_thread::get_id()), lastCheck_(std::chrono::steady_clock::now()) {}

bool PythonInterrupt::stopRequested() {
  if (stopped_.load()) return true;
  if (std::this_thread::get_id() != caller_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastCheck_ < kCheckInterval) return false;
  lastCheck_ = now;
  const pybind11::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  raised_ = std::make_exception_ptr(pybind11::error_already_set());  // takes the exception out of Python's state
  stopped_.store(true);
  return true;
}

study::RunControl PythonInterrupt::runControl(study::ProgressSink* progress) {
  return {[this] { return stopRequested(); }, {}, progress};
}

void PythonInterrupt::rethrowIfRaised() const {
  if (raised_) std::rethrow_exception(raised_);
}

}  // namespace buoysim::python
