#include "core/line/kinematics.hpp"

#include <cmath>
#include <utility>

#include "core/model/state.hpp"

namespace buoysim {

namespace {

// Stretched length |d|, summed as (dx^2 + dy^2) + dz^2 everywhere, so that the strain of
// the hysteresis update is that of the right-hand side to the last bit.
double elementLength(const Vec3& d) { return std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()); }

// An element's direction, length, strain and strain rate from the difference of its ends'
// positions d and velocities dv (eq. 6, 12, 14): the one formula of computeKinematics and
// elementStretch, so that both give the same bits.
struct ElementGeometry {
  Vec3 tangent;
  double length_m, strain, strainRate_1_s;
};
ElementGeometry elementGeometry(const Vec3& d, const Vec3& dv, double restLength_m) {
  const double length = elementLength(d);
  const double inverseLength = length > 0.0 ? 1.0 / length : 0.0;
  const Vec3 t = d * inverseLength;
  return {t, length, (length - restLength_m) / restLength_m,
          (t.x() * dv.x() + t.y() * dv.y() + t.z() * dv.z()) / restLength_m};
}

}  // namespace

void Kinematics::resize(int elements) {
  for (auto* nodeField : {&position_m, &velocity_m_s, &waterVelocity_m_s}) nodeField->assign(elements + 1, Vec3::Zero());
  for (auto* elementField : {&tangent, &relativeVelocity_m_s}) elementField->assign(elements, Vec3::Zero());
  for (auto* elementField : {&length_m, &strain, &strainRate_1_s}) elementField->assign(elements, 0.0);
}

void computeKinematics(const Model& model, const Ocean& ocean, double t_s, std::span<const double> state,
                       Kinematics& kin) {
  const int n = model.elementCount();
  const std::span<const double> y = lineState(model, state);
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    kin.position_m[i] = StateLayout::position(y, i);
    kin.velocity_m_s[i] = StateLayout::velocity(y, i);
  }
  if (!model.hasSinker) {
    kin.position_m[n] = model.anchor_m;
    kin.velocity_m_s[n] = Vec3::Zero();
  }
  if (model.prescribedTop()) {  // node 0 follows its motion, whatever its (inert) state rows hold
    const TopKinematics top = model.top.path(t_s);
    kin.position_m[0] = top.position_m;
    kin.velocity_m_s[0] = top.velocity_m_s;
  }

  ocean.waterVelocities_m_s(kin.position_m, t_s, kin.waterVelocity_m_s, kin.seaCache);

  for (int e = 0; e < n; ++e) {
    const ElementGeometry geometry = elementGeometry(kin.position_m[e + 1] - kin.position_m[e],
                                                     kin.velocity_m_s[e + 1] - kin.velocity_m_s[e], model.restLength_m[e]);
    kin.tangent[e] = geometry.tangent;
    kin.length_m[e] = geometry.length_m;
    kin.strain[e] = geometry.strain;
    kin.strainRate_1_s[e] = geometry.strainRate_1_s;
    // eq. 21 at both ends, averaged: the relative velocity at the element's midpoint.
    kin.relativeVelocity_m_s[e] = 0.5 * (kin.waterVelocity_m_s[e] - kin.velocity_m_s[e] + kin.waterVelocity_m_s[e + 1] -
                                         kin.velocity_m_s[e + 1]);
  }
}

void computeStrains(const Model& model, double t_s, std::span<const double> state, std::span<double> strain) {
  const int n = model.elementCount();
  const std::span<const double> y = lineState(model, state);
  const Vec3 top_m = model.prescribedTop() ? model.top.path(t_s).position_m : StateLayout::position(y, 0);
  for (int e = 0; e < n; ++e) {
    const Vec3 lower = e + 1 < model.freeNodeCount() ? StateLayout::position(y, e + 1) : model.anchor_m;
    const double length = elementLength(lower - (e == 0 ? top_m : StateLayout::position(y, e)));
    strain[e] = (length - model.restLength_m[e]) / model.restLength_m[e];
  }
}

ElementStretch elementStretch(const Model& model, double t_s, std::span<const double> state, int e) {
  const std::span<const double> y = lineState(model, state);
  // Node i as computeKinematics places it: from the state, the fixed anchor at rest, or the
  // prescribed top where its motion is at t_s.
  const auto node = [&](int i) -> std::pair<Vec3, Vec3> {
    if (i == 0 && model.prescribedTop()) {
      const TopKinematics top = model.top.path(t_s);
      return {top.position_m, top.velocity_m_s};
    }
    if (i < model.freeNodeCount()) return {StateLayout::position(y, i), StateLayout::velocity(y, i)};
    return {model.anchor_m, Vec3::Zero()};
  };
  const auto [upperPosition_m, upperVelocity_m_s] = node(e);
  const auto [lowerPosition_m, lowerVelocity_m_s] = node(e + 1);
  const ElementGeometry geometry =
      elementGeometry(lowerPosition_m - upperPosition_m, lowerVelocity_m_s - upperVelocity_m_s, model.restLength_m[e]);
  return {geometry.strain, geometry.strainRate_1_s};
}

}  // namespace buoysim
