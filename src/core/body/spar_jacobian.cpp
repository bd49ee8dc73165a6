#include "core/body/spar_jacobian.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "core/body/spar_motion.hpp"

namespace buoysim {

namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using Column6 = Eigen::Matrix<double, 6, 1>;  // [padeye acceleration; angles' second derivatives]

Column6 accelerationsOf(const SparModel& spar, const SparPose& pose, const SparLoad& load, const SparStageState& state) {
  const SparAcceleration a = sparAcceleration(spar, pose, load, state.linePull_N, state.lineNodeMass_kg);
  Column6 result;
  result << a.padeye_m_s2, a.angles_rad_s2;
  return result;
}

// The body's stage at a fixed pull, with the sea at the hull held: its accelerations.
Column6 stageAccelerations(const SparModel& spar, const Ocean& ocean, const Wind& wind, const SparWater& water,
                           std::span<const double> head, const Vec3& padeye_m, const Vec3& padeyeVelocity_m_s,
                           const SparStageState& state) {
  const SparPose pose = sparPose(spar, head, padeye_m, padeyeVelocity_m_s);
  return accelerationsOf(spar, pose, sparLoad(spar, ocean, water, wind, pose), state);
}

// Forward differences' step for a component of value x: as difference_jacobian.cpp's.
double stepFor(double x) { return std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(x), 1e-3); }

// Column c of the 3x3 blocks d(angles'')/d(...) (rows of block 0) and d(a_P)/d(...) (rows of
// block 1) from a 6-vector of derivatives.
void setColumn(double* headRows, double* padeyeRows, int c, const Column6& d) {
  for (int r = 0; r < 3; ++r) {
    padeyeRows[3 * r + c] = d[r];
    headRows[3 * r + c] = d[3 + r];
  }
}

}  // namespace

void writeSparJacobianRows(const SparModel& spar, const Ocean& ocean, const Wind& wind, const SparWater& water,
                           const SparStageState& state, const LinePullDerivatives& pull, KinematicMatrix& matrix) {
  constexpr int kHead = 0, kPadeye = 1, kNext = 2;  // blocks: o = j - i + 1 for block i's rows
  const auto slot = [](int i, int j) { return i == 0 && j == kNext ? KinematicMatrix::kHeadReach : j - i + 1; };
  const SparPose pose = sparPose(spar, state.head, state.padeye_m, state.padeyeVelocity_m_s);
  const SparLoad load = sparLoad(spar, ocean, water, wind, pose);
  const Column6 base = accelerationsOf(spar, pose, load, state);
  const Eigen::Matrix<double, 6, 3> byPull = sparAccelerationByLinePull(spar, pose, load, state.lineNodeMass_kg);

  // The head block: the angles (q) and their rates (v), by differences.
  std::array<double, 6> head;
  std::copy(state.head.begin(), state.head.end(), head.begin());
  for (int c = 0; c < 6; ++c) {
    const double saved = head[c], step = stepFor(saved);
    head[c] = saved + step;
    const Column6 d = (stageAccelerations(spar, ocean, wind, water, head, state.padeye_m, state.padeyeVelocity_m_s,
                                          state) -
                       base) /
                      (head[c] - saved);
    head[c] = saved;
    const bool rate = c >= 3;
    setColumn(rate ? matrix.vv(kHead, slot(kHead, kHead)) : matrix.vq(kHead, slot(kHead, kHead)),
              rate ? matrix.vv(kPadeye, slot(kPadeye, kHead)) : matrix.vq(kPadeye, slot(kPadeye, kHead)), c % 3, d);
  }
  // The padeye: the body's stage by differences, plus the pull's change through G.
  for (int c = 0; c < 6; ++c) {
    Vec3 position = state.padeye_m, velocity = state.padeyeVelocity_m_s;
    double& component = c < 3 ? position[c] : velocity[c - 3];
    const double saved = component, step = stepFor(saved);
    component = saved + step;
    const double increment = component - saved;
    const Column6 stage =
        (stageAccelerations(spar, ocean, wind, water, state.head, position, velocity, state) - base) / increment;
    const bool byVelocity = c >= 3;
    const Column6 d =
        stage + byPull * (byVelocity ? pull.byPadeyeVelocity.col(c - 3) : pull.byPadeyePosition.col(c));
    setColumn(byVelocity ? matrix.vv(kHead, slot(kHead, kPadeye)) : matrix.vq(kHead, slot(kHead, kPadeye)),
              byVelocity ? matrix.vv(kPadeye, slot(kPadeye, kPadeye)) : matrix.vq(kPadeye, slot(kPadeye, kPadeye)),
              c % 3, d);
  }
  // Node 1: through the pull alone.
  const Eigen::Matrix<double, 6, 3> byNextPosition = byPull * pull.byNextPosition;
  const Eigen::Matrix<double, 6, 3> byNextVelocity = byPull * pull.byNextVelocity;
  Eigen::Map<RowMajor3>(matrix.vq(kPadeye, slot(kPadeye, kNext))) = byNextPosition.topRows<3>();
  Eigen::Map<RowMajor3>(matrix.vv(kPadeye, slot(kPadeye, kNext))) = byNextVelocity.topRows<3>();
  Eigen::Map<RowMajor3>(matrix.vq(kHead, slot(kHead, kNext))) = byNextPosition.bottomRows<3>();
  Eigen::Map<RowMajor3>(matrix.vv(kHead, slot(kHead, kNext))) = byNextVelocity.bottomRows<3>();
}

}  // namespace buoysim
