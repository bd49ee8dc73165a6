// Picks, from frames that arrive in time order, those at a sorted list of wanted times (the
// output grid of the recorder, a video's frame times), matched by sameTime: the first frame
// at a wanted time takes it, frames at no wanted time are passed over.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/simulation.hpp"

namespace buoysim {

class TimeCursor {
 public:
  explicit TimeCursor(std::vector<double> times_s);
  // Whether time_s is the next wanted time not yet taken (then it is taken); times passed
  // without a frame are skipped. Call with non-decreasing times.
  bool take(double time_s);

 private:
  std::vector<double> times_s_;
  std::size_t next_ = 0;
};

// The times to simulate for the output grid and extra frames (a video's; both sorted): their
// union, in which an extra time that names a grid time (sameTime) is that grid time. One frame
// then serves both, and it is the grid's sample, the one a run without the extra frames
// records (a video's start_s + k / fps and the grid's k * output_dt_s often differ by an ulp).
std::vector<double> mergedFrameTimes(std::span<const double> grid_s, std::span<const double> extra_s);

// A sink that passes on only the frames at the given sorted times (a TimeCursor); the
// others are accepted and dropped. Copies share one cursor.
FrameSink atTimes(std::vector<double> times_s, FrameSink sink);

}  // namespace buoysim
