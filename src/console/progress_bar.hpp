// A one-line progress bar on stderr, drawn only when stderr is a terminal (never in logs or
// CI output), redrawn at most ten times a second: the progress sink of the command line and
// of Python's progress=True (study/run_control.hpp). One task at a time; a sink may serve
// several tasks in turn.
#pragma once

#include <chrono>
#include <string>

#include "study/run_control.hpp"

namespace buoysim::console {

class ProgressBar : public study::ProgressSink {
 public:
  ProgressBar() = default;
  ~ProgressBar() override;
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // total: the amount of work (e.g. simulated seconds or frames); rateUnit labels the speed,
  // work per wall second, e.g. "x real time" or "frames/s".
  void begin(const std::string& label, double total, const std::string& rateUnit) override;
  void advance(double done) override;
  // completed: draws 100 %; either way ends the line.
  void end(bool completed) override;

 private:
  void draw(double done);

  std::string label_;
  double total_ = 0.0;
  std::string rateUnit_;
  bool shown_ = false;  // a task is under way and stderr is a terminal
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace buoysim::console
