#include "core/line/kinematics.hpp"

#include <cmath>

#include "core/model/state.hpp"

namespace buoysim {

namespace {

// Stretched length |d|, summed as (dx^2 + dy^2) + dz^2 everywhere, so that the strain of
// the hysteresis update is that of the right-hand side to the last bit.
double elementLength(const Vec3& d) { return std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()); }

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
    const Vec3 d = kin.position_m[e + 1] - kin.position_m[e];
    const double length = elementLength(d);
    const double inverseLength = length > 0.0 ? 1.0 / length : 0.0;
    const double restLength = model.restLength_m[e];
    const Vec3 t = d * inverseLength;
    kin.tangent[e] = t;
    kin.length_m[e] = length;
    kin.strain[e] = (length - restLength) / restLength;
    const Vec3 dv = kin.velocity_m_s[e + 1] - kin.velocity_m_s[e];
    kin.strainRate_1_s[e] = (t.x() * dv.x() + t.y() * dv.y() + t.z() * dv.z()) / restLength;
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

}  // namespace buoysim
