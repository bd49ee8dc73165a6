// A one-line progress bar on stderr, drawn only when stderr is a terminal (never in logs or
// CI output). Redraws at most ten times a second.
#pragma once

#include <chrono>
#include <string>

namespace buoysim::study {

class ProgressBar {
 public:
  // total: the amount of work (e.g. simulated seconds or frames); rateUnit labels the speed,
  // e.g. "x real time" with rateScale = 1 (work per wall second) or "frames/s". An empty
  // label draws nothing (a caller that shows its own progress line).
  ProgressBar(std::string label, double total, std::string rateUnit);
  ~ProgressBar();
  void update(double done);
  void finish();  // draws 100 % (when shown) and ends the line

 private:
  void draw(double done);

  std::string label_;
  double total_;
  std::string rateUnit_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace buoysim::study
