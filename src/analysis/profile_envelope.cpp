#include "analysis/profile_envelope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace buoysim {

void ProfileEnvelope::include(std::span<const double> x_m, std::span<const double> z_down_m) {
  if (x_m.size() != z_down_m.size()) {
    throw std::invalid_argument("ProfileEnvelope: x and z have different node counts");
  }
  if (empty()) {
    xMin_m.assign(x_m.begin(), x_m.end());
    xMax_m.assign(x_m.begin(), x_m.end());
    zMin_down_m.assign(z_down_m.begin(), z_down_m.end());
    zMax_down_m.assign(z_down_m.begin(), z_down_m.end());
    return;
  }
  if (x_m.size() != nodeCount()) {
    throw std::invalid_argument("ProfileEnvelope: profile has " + std::to_string(x_m.size()) +
                                " nodes, envelope " + std::to_string(nodeCount()));
  }
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    xMin_m[i] = std::min(xMin_m[i], x_m[i]);
    xMax_m[i] = std::max(xMax_m[i], x_m[i]);
    zMin_down_m[i] = std::min(zMin_down_m[i], z_down_m[i]);
    zMax_down_m[i] = std::max(zMax_down_m[i], z_down_m[i]);
  }
}

void ProfileEnvelope::validate() const {
  const std::size_t n = xMin_m.size();
  if (xMax_m.size() != n || zMin_down_m.size() != n || zMax_down_m.size() != n) {
    throw std::invalid_argument("ProfileEnvelope: min/max arrays have different lengths");
  }
}

EnvelopeOutline envelopeOutline(const ProfileEnvelope& envelope, double xPixelsPerZPixel) {
  envelope.validate();
  const std::size_t n = envelope.nodeCount();
  EnvelopeOutline outline;
  if (n < 2) return outline;
  // Work in page-proportional coordinates (u = x scaled, z) so normals are true normals.
  const double s = xPixelsPerZPixel > 0.0 ? xPixelsPerZPixel : 1.0;
  std::vector<double> cu(n), cz(n);
  for (std::size_t i = 0; i < n; ++i) {
    cu[i] = 0.5 * (envelope.xMin_m[i] + envelope.xMax_m[i]) * s;
    cz[i] = 0.5 * (envelope.zMin_down_m[i] + envelope.zMax_down_m[i]);
  }
  std::vector<double> plusU(n), plusZ(n), minusU(n), minusZ(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? i : i + 1;
    double tu = cu[b] - cu[a];
    double tz = cz[b] - cz[a];
    const double length = std::hypot(tu, tz);
    if (length > 0.0) {
      tu /= length;
      tz /= length;
    } else {
      tu = 1.0;
      tz = 0.0;
    }
    const double nu = -tz;
    const double nz = tu;
    const std::array<double, 4> cornerU = {envelope.xMin_m[i] * s, envelope.xMax_m[i] * s,
                                           envelope.xMin_m[i] * s, envelope.xMax_m[i] * s};
    const std::array<double, 4> cornerZ = {envelope.zMin_down_m[i], envelope.zMin_down_m[i],
                                           envelope.zMax_down_m[i], envelope.zMax_down_m[i]};
    double lowest = 0.0;
    double highest = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      const double offset = (cornerU[k] - cu[i]) * nu + (cornerZ[k] - cz[i]) * nz;
      lowest = std::min(lowest, offset);
      highest = std::max(highest, offset);
    }
    plusU[i] = cu[i] + highest * nu;
    plusZ[i] = cz[i] + highest * nz;
    minusU[i] = cu[i] + lowest * nu;
    minusZ[i] = cz[i] + lowest * nz;
  }
  for (std::size_t i = 0; i < n; ++i) {
    outline.x_m.push_back(plusU[i] / s);
    outline.z_down_m.push_back(plusZ[i]);
  }
  for (std::size_t i = n; i-- > 0;) {
    outline.x_m.push_back(minusU[i] / s);
    outline.z_down_m.push_back(minusZ[i]);
  }
  return outline;
}

}  // namespace buoysim
