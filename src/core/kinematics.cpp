#include "kinematics.hpp"

#include <cmath>

#include "state.hpp"

namespace buoysim {

void Kinematics::resize(int elements) {
  for (auto* nodeField : {&x_m, &z_m, &vx_m_s, &vz_m_s, &waterVx_m_s, &waterVz_m_s})
    nodeField->assign(elements + 1, 0.0);
  for (auto* elementField : {&tx, &tz, &length_m, &strain, &strainRate_1_s, &relVx_m_s, &relVz_m_s})
    elementField->assign(elements, 0.0);
}

void computeKinematics(const Model& model, const Ocean& ocean, double t_s, std::span<const double> y,
                       Kinematics& kin) {
  const int n = model.elementCount();
  using L = StateLayout;
  for (int i = 0; i < n; ++i) {
    const double* node = &y[L::kPerNode * i];
    kin.x_m[i] = node[L::kX];
    kin.z_m[i] = node[L::kZ];
    kin.vx_m_s[i] = node[L::kVX];
    kin.vz_m_s[i] = node[L::kVZ];
  }
  kin.x_m[n] = model.anchor_m.x;
  kin.z_m[n] = model.anchor_m.z;
  kin.vx_m_s[n] = 0.0;
  kin.vz_m_s[n] = 0.0;

  for (int i = 0; i <= n; ++i) {
    const Vec2 water = ocean.velocity_m_s(kin.x_m[i], kin.z_m[i], t_s);
    kin.waterVx_m_s[i] = water.x;
    kin.waterVz_m_s[i] = water.z;
  }

  for (int e = 0; e < n; ++e) {
    const double dx = kin.x_m[e + 1] - kin.x_m[e];
    const double dz = kin.z_m[e + 1] - kin.z_m[e];
    const double length = std::sqrt(dx * dx + dz * dz);
    const double inverseLength = length > 0.0 ? 1.0 / length : 0.0;
    const double restLength = model.restLength_m[e];
    kin.tx[e] = dx * inverseLength;
    kin.tz[e] = dz * inverseLength;
    kin.length_m[e] = length;
    kin.strain[e] = (length - restLength) / restLength;
    const double dvx = kin.vx_m_s[e + 1] - kin.vx_m_s[e];
    const double dvz = kin.vz_m_s[e + 1] - kin.vz_m_s[e];
    kin.strainRate_1_s[e] = (kin.tx[e] * dvx + kin.tz[e] * dvz) / restLength;
    // eq. 21 at both ends, averaged: the relative velocity at the element's midpoint.
    kin.relVx_m_s[e] = 0.5 * (kin.waterVx_m_s[e] - kin.vx_m_s[e] + kin.waterVx_m_s[e + 1] - kin.vx_m_s[e + 1]);
    kin.relVz_m_s[e] = 0.5 * (kin.waterVz_m_s[e] - kin.vz_m_s[e] + kin.waterVz_m_s[e + 1] - kin.vz_m_s[e + 1]);
  }
}

void computeStrains(const Model& model, std::span<const double> y, std::span<double> strain) {
  using L = StateLayout;
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const double* upper = &y[L::kPerNode * e];
    const double lowerX = e + 1 < n ? y[L::kPerNode * (e + 1) + L::kX] : model.anchor_m.x;
    const double lowerZ = e + 1 < n ? y[L::kPerNode * (e + 1) + L::kZ] : model.anchor_m.z;
    const double dx = lowerX - upper[L::kX];
    const double dz = lowerZ - upper[L::kZ];
    const double length = std::sqrt(dx * dx + dz * dz);  // as computeKinematics, to the last bit
    strain[e] = (length - model.restLength_m[e]) / model.restLength_m[e];
  }
}

}  // namespace buoysim
