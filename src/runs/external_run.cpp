#include "runs/external_run.hpp"

#include <algorithm>
#include <stdexcept>

namespace buoysim {

namespace {

std::vector<double> blend(const std::vector<double>& a, const std::vector<double>& b, double w) {
  std::vector<double> result(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) result[i] = (1.0 - w) * a[i] + w * (i < b.size() ? b[i] : a[i]);
  return result;
}

}  // namespace

Frame frameAt(const std::vector<Frame>& frames, double t_s) {
  if (frames.empty()) throw std::invalid_argument("frameAt: no frames");
  const auto after = std::lower_bound(frames.begin(), frames.end(), t_s,
                                      [](const Frame& frame, double t) { return frame.time_s < t; });
  if (after == frames.begin() || after == frames.end()) {
    Frame held = after == frames.end() ? frames.back() : frames.front();
    held.time_s = t_s;
    return held;
  }
  const Frame& b = *after;
  const Frame& a = *(after - 1);
  const double w = (t_s - a.time_s) / (b.time_s - a.time_s);
  Frame frame = w < 0.5 ? a : b;  // the scalars of the nearer one
  frame.time_s = t_s;
  frame.nodeX_m = blend(a.nodeX_m, b.nodeX_m, w);
  frame.nodeY_m = blend(a.nodeY_m, b.nodeY_m, w);
  frame.nodeZ_m = blend(a.nodeZ_m, b.nodeZ_m, w);
  frame.elementTension_N = blend(a.elementTension_N, b.elementTension_N, w);
  frame.elementStrain = blend(a.elementStrain, b.elementStrain, w);
  return frame;
}

}  // namespace buoysim
