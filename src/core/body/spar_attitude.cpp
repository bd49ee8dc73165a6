#include "core/body/spar_attitude.hpp"

#include <Eigen/LU>

namespace buoysim {

SparAttitude balanceSparAttitude(const SparModel& spar, const Ocean& calm, const Wind& wind, const Vec3& padeye_m,
                                 const Eigen::Vector2d& start_rad) {
  const auto loadAt = [&](const Eigen::Vector2d& angles) {
    const double head[SparStateLayout::kSize] = {angles.x(), angles.y(), 0.0, 0.0, 0.0, 0.0};
    return sparLoad(spar, calm, wind, 0.0, sparPose(spar, head, padeye_m, Vec3::Zero()));
  };
  const auto moments = [](const SparLoad& load) { return Eigen::Vector2d(load.load[3], load.load[4]); };
  const double tolerance_Nm = 1e-12 * spar.mass_kg * calm.gravity_m_s2() * spar.length_m;
  constexpr double kStep_rad = 1e-7, kLargestMove_rad = 0.1;  // at most ~6 degrees per iteration
  SparAttitude result;
  result.angles_rad = start_rad;
  result.load = loadAt(result.angles_rad);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d m = moments(result.load);
    if (m.lpNorm<Eigen::Infinity>() <= tolerance_Nm) {
      result.balanced = true;
      break;
    }
    Eigen::Matrix2d slope;
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector2d perturbed = result.angles_rad;
      perturbed[c] += kStep_rad;
      slope.col(c) = (moments(loadAt(perturbed)) - m) / kStep_rad;
    }
    Eigen::Vector2d step = slope.fullPivLu().solve(-m);
    if (!step.allFinite()) break;
    const double largest_rad = step.lpNorm<Eigen::Infinity>();
    if (largest_rad > kLargestMove_rad) step *= kLargestMove_rad / largest_rad;
    result.angles_rad += step;
    result.load = loadAt(result.angles_rad);
  }
  return result;
}

}  // namespace buoysim
