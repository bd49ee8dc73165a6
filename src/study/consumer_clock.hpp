// The wall time a run spends in its frame consumers beside the integration — drawing and
// encoding a video, a run's analysis, a VTK export — summed over their calls, so that the
// run's wall time and real-time factor (summary.json "run", the console) are the
// simulation's own, as `simulate` measures them, and not the video's.
#pragma once

#include <algorithm>
#include <chrono>

#include "core/simulation.hpp"

namespace buoysim::study {

class ConsumerClock {
 public:
  // Calls consume() (a frame handed to the consumers; it returns whether to go on), timed.
  template <class Consume>
  bool timed(Consume&& consume) {
    const auto begin = std::chrono::steady_clock::now();
    const bool keepGoing = consume();
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return keepGoing;
  }
  double seconds() const { return seconds_; }
  // The run's wall time without the consumers' share (a run whose integration threw has
  // none: it stays 0).
  void takeOffFrom(SimulationResult& run) const { run.wallTime_s = std::max(0.0, run.wallTime_s - seconds_); }

 private:
  double seconds_ = 0.0;
};

}  // namespace buoysim::study
