#include "render/whitecap_foam.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

float WhitecapFoam::breaking(float jacobian) {
  const float s = std::clamp((kOnsetJacobian - jacobian) / (kOnsetJacobian - kFullJacobian), 0.0f, 1.0f);
  return s * s * (3.0f - 2.0f * s);  // smoothstep
}

void WhitecapFoam::renew(double dt_s, const std::vector<float>& jacobians) {
  const auto decay = static_cast<float>(std::exp(-dt_s / kFade_s));
  for (std::size_t k = 0; k < cover_.size(); ++k) cover_[k] = std::max(cover_[k] * decay, breaking(jacobians[k]));
}

void WhitecapFoam::advance(double t_s, std::size_t labels,
                           const std::function<const std::vector<float>&(double)>& jacobiansAt) {
  double from_s = time_s_;
  if (!remembers_ || cover_.size() != labels || t_s < time_s_ || t_s - time_s_ > kMemory_s) {
    // No past to go on: replay the memory's span, from nothing.
    from_s = t_s - kMemory_s;
    cover_.assign(labels, 0.0f);
    renew(0.0, jacobiansAt(from_s));
  }
  const int steps = std::max(1, static_cast<int>(std::ceil((t_s - from_s) / kStep_s)));
  const double step_s = (t_s - from_s) / steps;
  for (int k = 1; k < steps; ++k) renew(step_s, jacobiansAt(from_s + k * step_s));
  renew(step_s, jacobiansAt(t_s));
  time_s_ = t_s;
  remembers_ = true;
}

}  // namespace buoysim
