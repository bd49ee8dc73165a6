#include "core/sea/ocean.hpp"

#include "core/sea/startup_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

// eq. 31: omega^2 = g k tanh(k h). Newton from Eckart's explicit approximation, which is
// within a few percent everywhere, so a handful of iterations reach machine precision.
double solveDispersion(double omega_rad_s, double depth_m, double gravity_m_s2) {
  if (omega_rad_s <= 0.0) return 0.0;
  const double deepK = omega_rad_s * omega_rad_s / gravity_m_s2;
  double k = deepK / std::sqrt(std::tanh(deepK * depth_m));
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double th = std::tanh(k * depth_m);
    const double residual = gravity_m_s2 * k * th - omega_rad_s * omega_rad_s;
    const double slope = gravity_m_s2 * (th + k * depth_m * (1.0 - th * th));
    const double step = residual / slope;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

Ocean::Ocean(const WaterDef& water, const WaveDef& waves, const CurrentDef& current)
    : depth_m_(water.depth_m),
      density_kg_m3_(water.density_kg_m3),
      gravity_m_s2_(water.gravity_m_s2),
      current_(current, water.depth_m),
      direction_rad_(waves.direction_deg * std::numbers::pi / 180.0),
      heading_(horizontalHeading(direction_rad_)),
      amplitude_m_(waves.type == WaveType::Airy ? 0.5 * waves.height_m : 0.0),
      period_s_(waves.period_s),
      ramp_s_(waves.ramp_s) {
  if (amplitude_m_ > 0.0) {
    omega_rad_s_ = 2.0 * std::numbers::pi / period_s_;
    k_rad_m_ = solveDispersion(omega_rad_s_, depth_m_, gravity_m_s2_);
    bottomReflection_ = std::exp(-2.0 * k_rad_m_ * depth_m_);
  }
  if (waves.type == WaveType::Jonswap || waves.type == WaveType::Spectrum || waves.type == WaveType::Record)
    sea_ = std::make_shared<const IrregularSea>(seaComponents(waves, water), depth_m_, waves.ramp_s,
                                                waves.kinematics, waves.kinematics_grid);
}

double Ocean::wavelength_m() const {
  const double k_rad_m = waveNumber_rad_m();
  return k_rad_m > 0.0 ? 2.0 * std::numbers::pi / k_rad_m : 0.0;
}

double Ocean::angularFrequency_rad_s() const {
  return sea_ ? 2.0 * std::numbers::pi / sea_->peakPeriod_s() : omega_rad_s_;
}

double Ocean::amplitude_m(double t_s) const {
  return amplitude_m_ * startupRamp(t_s, ramp_s_);  // a * 1/2 (...) rounds as (a / 2) (...)
}

double Ocean::elevation_m(double x_m, double y_m, double t_s) const {
  if (sea_) return sea_->elevation_m(x_m, y_m, t_s);
  if (amplitude_m_ == 0.0) return 0.0;
  return amplitude_m(t_s) * std::cos(phase_rad(x_m, y_m, t_s));
}

namespace {
// cosh(k(h - Z)) / sinh(kh) and sinh(k(h - Z)) / sinh(kh), written with decaying
// exponentials only (no overflow in deep water) and one exp call:
// e^{-kZ} (1 +- e^{-2k(h-Z)}) / (1 - e^{-2kh}), with bottom = e^{-2kh}.
struct DepthDecay {
  double horizontal;
  double vertical;
};
DepthDecay depthDecay(double k, double depth_m, double bottom, double z_m) {
  const double zClamped = std::clamp(z_m, 0.0, depth_m);
  if (k * zClamped > 300.0) return {0.0, 0.0};
  const double decay = std::exp(-k * zClamped);
  const double reflected = bottom / (decay * decay);   // e^{-2k(h-Z)} <= 1
  const double scale = decay / (1.0 - bottom);
  return {scale * (1.0 + reflected), scale * (1.0 - reflected)};
}
}  // namespace

// psi = k (X cos theta_w + Y sin theta_w) - omega t. For theta_w = 0 this is k X - omega t
// to the last bit (cos 0 = 1, sin 0 = 0).
double Ocean::phase_rad(double x_m, double y_m, double t_s) const {
  return k_rad_m_ * (x_m * heading_.x() + y_m * heading_.y()) - omega_rad_s_ * t_s;
}

// eq. 32 differentiated in time; the sign makes the flow under a crest move with the wave.
// The horizontal particle velocity points along the wave's heading.
Vec3 Ocean::velocity_m_s(const Vec3& position_m, double t_s) const {
  const Vec3 current_m_s = current_.velocity_m_s(position_m.z());
  if (sea_) return current_m_s + sea_->velocity_m_s(position_m, t_s);
  if (amplitude_m_ == 0.0) return current_m_s;
  const double a = amplitude_m(t_s);
  const DepthDecay decay = depthDecay(k_rad_m_, depth_m_, bottomReflection_, position_m.z());
  const double phase = phase_rad(position_m.x(), position_m.y(), t_s);
  const double aw = a * omega_rad_s_;
  const double horizontal_m_s = aw * decay.horizontal * std::cos(phase);
  return {horizontal_m_s * heading_.x() + current_m_s.x(), horizontal_m_s * heading_.y() + current_m_s.y(),
          -aw * decay.vertical * std::sin(phase)};
}

// eq. 32 and its time derivative (dpsi/dt = -omega; the ramp's slow change left out); the
// dynamic pressure rho g a cosh(k(h - Z)) / cosh(kh) cos psi, written rho (omega^2 / k) a x the
// horizontal decay by the dispersion relation.
Ocean::WaterMotion Ocean::waterMotion(const Vec3& position_m, double t_s) const {
  WaterMotion motion;
  const Vec3 current_m_s = current_.velocity_m_s(position_m.z());
  if (sea_) {
    const IrregularSea::Motion waves = sea_->motion(position_m, t_s);
    return {current_m_s + waves.velocity_m_s, waves.acceleration_m_s2, density_kg_m3_ * waves.pressure_m2_s2};
  }
  motion.velocity_m_s = current_m_s;
  if (amplitude_m_ == 0.0) return motion;
  const double a = amplitude_m(t_s);
  const DepthDecay decay = depthDecay(k_rad_m_, depth_m_, bottomReflection_, position_m.z());
  const double phase = phase_rad(position_m.x(), position_m.y(), t_s);
  const double cosPhase = std::cos(phase), sinPhase = std::sin(phase);
  const double aw = a * omega_rad_s_, aww = aw * omega_rad_s_;
  motion.velocity_m_s += Vec3(aw * decay.horizontal * cosPhase * heading_.x(), aw * decay.horizontal * cosPhase * heading_.y(),
                              -aw * decay.vertical * sinPhase);
  motion.acceleration_m_s2 = {aww * decay.horizontal * sinPhase * heading_.x(),
                              aww * decay.horizontal * sinPhase * heading_.y(), aww * decay.vertical * cosPhase};
  motion.dynamicPressure_Pa = density_kg_m3_ * aww / k_rad_m_ * decay.horizontal * cosPhase;
  return motion;
}

void Ocean::waterMotionsAlongAxis(const Vec3& origin_m, const Vec3& axis, std::span<const double> heights_m,
                                  double t_s, double etaRef_m, std::span<WaterMotion> out,
                                  SeaAxisScratch& scratch) const {
  if (!sea_) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = waterMotion(origin_m + heights_m[i] * axis, t_s);
    return;
  }
  scratch.motions.resize(out.size());
  sea_->axisMotions(origin_m, axis, heights_m, t_s, etaRef_m, scratch.motions, scratch);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Vec3 point_m = origin_m + heights_m[i] * axis;
    const IrregularSea::Motion& waves = scratch.motions[i];
    out[i] = {current_.velocity_m_s(point_m.z()) + waves.velocity_m_s, waves.acceleration_m_s2,
              density_kg_m3_ * waves.pressure_m2_s2};
  }
}

Ocean::Orbit Ocean::orbit_m(double z_m) const {
  if (sea_ || amplitude_m_ == 0.0) return {};
  const DepthDecay decay = depthDecay(k_rad_m_, depth_m_, bottomReflection_, z_m);
  return {amplitude_m_ * decay.horizontal, amplitude_m_ * decay.vertical};
}

// eq. 32: particle displacements; zeta at Z = 0 is -eta (Z down).
Vec3 Ocean::displacement_m(const Vec3& position_m, double t_s) const {
  if (sea_) return sea_->displacement_m(position_m, t_s);
  if (amplitude_m_ == 0.0) return Vec3::Zero();
  const double a = amplitude_m(t_s);
  const DepthDecay decay = depthDecay(k_rad_m_, depth_m_, bottomReflection_, position_m.z());
  const double phase = phase_rad(position_m.x(), position_m.y(), t_s);
  const double xi_m = -a * decay.horizontal * std::sin(phase);
  return {xi_m * heading_.x(), xi_m * heading_.y(), -a * decay.vertical * std::cos(phase)};
}

void Ocean::waterVelocities_m_s(std::span<const Vec3> positions_m, double t_s, std::span<Vec3> velocity_m_s,
                                SeaCache& cache) const {
  if (!sea_) {
    for (size_t i = 0; i < positions_m.size(); ++i) velocity_m_s[i] = this->velocity_m_s(positions_m[i], t_s);
    return;
  }
  sea_->waterVelocities_m_s(positions_m, t_s, velocity_m_s, cache);
  for (size_t i = 0; i < positions_m.size(); ++i) velocity_m_s[i] += current_.velocity_m_s(positions_m[i].z());
}

void Ocean::elevationGrid_m(double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                            std::span<double> out_m) const {
  if (sea_) return sea_->elevationGrid_m(x0_m, dx_m, nx, y0_m, dy_m, ny, t_s, out_m);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out_m[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)] =
          elevation_m(x0_m + i * dx_m, y0_m + j * dy_m, t_s);
}

Ocean Ocean::withoutWaves() const {
  Ocean calm = *this;
  calm.amplitude_m_ = 0.0;
  calm.sea_.reset();
  return calm;
}

}  // namespace buoysim
