#include "core/model/top_motion.hpp"

#include <algorithm>
#include <boost/math/interpolators/cubic_hermite.hpp>
#include <boost/math/interpolators/makima.hpp>
#include <cmath>
#include <numbers>

#include "core/sea/startup_ramp.hpp"

namespace buoysim {

namespace {

constexpr double kDegree_rad = std::numbers::pi / 180.0;
// The table's acceleration (only the fairlead force's inertia term uses it) is the central
// difference of the interpolant's exact slope over this step.
constexpr double kSlopeDifference_s = 1e-4;

std::vector<double> component(const std::vector<Vec3>& vectors, int axis) {
  std::vector<double> values(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) values[i] = vectors[i][axis];
  return values;
}

}  // namespace

TopMotion::TopMotion(const TopDef& def, const Ocean& ocean)
    : prescribed_(def.type == TopType::Prescribed), type_(def.motion), ramp_s_(def.ramp_s) {
  if (!prescribed_) return;
  meanPosition_m_ = {def.mean_x_m, def.mean_y_m, def.mean_z_m};
  switch (type_) {
    case TopMotionType::Sinusoid: {
      const std::array<const AxisSinusoidDef*, 3> axes{&def.x, &def.y, &def.z};
      for (int c = 0; c < 3; ++c) {
        amplitude_m_[c] = axes[c]->amplitude_m;
        angularFrequency_rad_s_[c] = 2.0 * std::numbers::pi / axes[c]->period_s;
        phase_rad_[c] = axes[c]->phase_deg * kDegree_rad;
      }
      break;
    }
    case TopMotionType::AiryParticle: {
      // eq. 32 at the particle's mean position, with the waves' own ramp.
      const Ocean::Orbit orbit = ocean.orbit_m(meanPosition_m_.z());
      horizontalAmplitude_m_ = orbit.horizontal_m;
      verticalAmplitude_m_ = orbit.vertical_m;
      waveNumber_rad_m_ = ocean.waveNumber_rad_m();
      omega_rad_s_ = ocean.angularFrequency_rad_s();
      waveHeading_ = ocean.waveHeading();
      ramp_s_ = ocean.rampDuration_s();
      break;
    }
    case TopMotionType::Table: {
      const TopTableDef& table = def.table;
      meanPosition_m_ = table.position_m.front();
      tableStart_s_ = table.time_s.front();
      tableEnd_s_ = table.time_s.back();
      for (int c = 0; c < 3; ++c) {
        std::vector<double> times = table.time_s;
        std::vector<double> values = component(table.position_m, c);
        if (!table.velocity_m_s.empty()) {
          auto curve = boost::math::interpolators::cubic_hermite<std::vector<double>>(
              std::move(times), std::move(values), component(table.velocity_m_s, c));
          tableValue_[c] = [curve](double t) { return curve(t); };
          tableSlope_[c] = [curve](double t) { return curve.prime(t); };
        } else {
          auto curve = boost::math::interpolators::makima<std::vector<double>>(std::move(times), std::move(values));
          tableValue_[c] = [curve](double t) { return curve(t); };
          tableSlope_[c] = [curve](double t) { return curve.prime(t); };
        }
      }
      break;
    }
  }
}

TopMotion::Excursion TopMotion::excursion(double t_s, bool withAcceleration) const {
  Excursion u;
  switch (type_) {
    case TopMotionType::Sinusoid:
      for (int c = 0; c < 3; ++c) {
        const double w = angularFrequency_rad_s_[c], phase = w * t_s + phase_rad_[c];
        u.value[c] = amplitude_m_[c] * std::sin(phase);
        u.rate[c] = amplitude_m_[c] * w * std::cos(phase);
        u.acceleration[c] = -amplitude_m_[c] * w * w * std::sin(phase);
      }
      break;
    case TopMotionType::AiryParticle: {
      // xi = -a_h sin(psi) along the heading, zeta = -a_v cos(psi) (Z down), psi = k x.heading - omega t.
      const double psi = waveNumber_rad_m_ * meanPosition_m_.dot(waveHeading_) - omega_rad_s_ * t_s;
      const double w = omega_rad_s_, s = std::sin(psi), c = std::cos(psi);
      u.value = -horizontalAmplitude_m_ * s * waveHeading_;
      u.value.z() = -verticalAmplitude_m_ * c;
      u.rate = horizontalAmplitude_m_ * w * c * waveHeading_;
      u.rate.z() = -verticalAmplitude_m_ * w * s;
      u.acceleration = horizontalAmplitude_m_ * w * w * s * waveHeading_;
      u.acceleration.z() = verticalAmplitude_m_ * w * w * c;
      break;
    }
    case TopMotionType::Table: {
      const double t = std::clamp(t_s, tableStart_s_, tableEnd_s_);
      const bool inside = t_s >= tableStart_s_ && t_s <= tableEnd_s_;
      for (int c = 0; c < 3; ++c) {
        u.value[c] = tableValue_[c](t) - meanPosition_m_[c];
        if (!inside) continue;  // held at the end row, at rest
        u.rate[c] = tableSlope_[c](t);
        if (!withAcceleration) continue;
        const double before = std::max(t - kSlopeDifference_s, tableStart_s_);
        const double after = std::min(t + kSlopeDifference_s, tableEnd_s_);
        u.acceleration[c] = (tableSlope_[c](after) - tableSlope_[c](before)) / (after - before);
      }
      break;
    }
  }
  return u;
}

// p = p0 + r u, v = r' u + r u', a = r'' u + 2 r' u' + r u''.
TopKinematics TopMotion::kinematics(double t_s, bool withAcceleration) const {
  TopKinematics top;
  if (!prescribed_) return top;
  const Excursion u = excursion(t_s, withAcceleration);
  const StartupRamp r = startupRampWithRates(t_s, ramp_s_);
  top.position_m = meanPosition_m_ + r.value * u.value;
  top.velocity_m_s = r.rate_1_s * u.value + r.value * u.rate;
  if (withAcceleration)
    top.acceleration_m_s2 = r.acceleration_1_s2 * u.value + 2.0 * r.rate_1_s * u.rate + r.value * u.acceleration;
  return top;
}

TopKinematics TopMotion::at(double t_s) const { return kinematics(t_s, true); }
TopKinematics TopMotion::path(double t_s) const { return kinematics(t_s, false); }

}  // namespace buoysim
