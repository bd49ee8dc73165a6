// How a caller steers and watches the long work of study (a run, a sweep, a video): a stop
// callback asked once after each finished sample or frame, and a progress sink told how far
// the work got. The front ends provide both: the command line its signal flag (app/interrupt)
// and a progress bar on the terminal, Python its KeyboardInterrupt check
// (python/python_interrupt) and the same bar when progress=True. Nothing here reads a
// process-wide flag or prints.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace buoysim::study {

using StopRequested = std::function<bool()>;

// Where study reports the progress of one task at a time; advance is called from one thread
// at a time (a pool reports under its lock).
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // A task starts: its label ("simulate", "sweep fig7_current"), its total work (simulated
  // seconds, frames, runs) and the unit its rate is shown in ("x real time", "frames/s").
  virtual void begin(const std::string& label, double total, const std::string& rateUnit) = 0;
  virtual void advance(double done) = 0;
  // The task ended: completed (all its work done) or stopped by an exception.
  virtual void end(bool completed) = 0;
};

struct RunControl {
  RunControl() = default;
  RunControl(StopRequested stepStop, StopRequested look = {}, ProgressSink* sink = nullptr)
      : stopAfterStep(std::move(stepStop)), stopRequested(std::move(look)), progress(sink) {}

  // Asked once after each finished sample or frame: true stops the work there, its outputs
  // complete (Interrupted). The command line's also counts the steps for its test hook.
  StopRequested stopAfterStep;
  // A look that counts no step (the preview pass before a video, the check before a pool
  // starts another run); null: stopAfterStep.
  StopRequested stopRequested;
  ProgressSink* progress = nullptr;  // null: no progress reported

  bool stepStops() const { return stopAfterStep && stopAfterStep(); }
  bool stopAsked() const { return stopRequested ? stopRequested() : stepStops(); }
};

// One task's progress on a sink (none when null); ends it as stopped unless finished, so that
// an exception leaves the sink's line closed.
class ProgressReport {
 public:
  ProgressReport(ProgressSink* sink, const std::string& label, double total, const std::string& rateUnit);
  ~ProgressReport();
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;

  void update(double done) {
    if (sink_) sink_->advance(done);
  }
  void finish();

 private:
  ProgressSink* sink_;
};

}  // namespace buoysim::study
