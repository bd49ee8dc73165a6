#include "core/sea/irregular_sea.hpp"

#include "core/sea/sea_kernel.hpp"
#include "core/sea/startup_ramp.hpp"
#include "core/sea/simd/vector_exp.hpp"
#include "core/sea/simd/vector_trig.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace buoysim {

namespace {

// k_max times the anchor grid's step: offsets from the nearest anchor stay within half of it
// per axis, where the kernel's series (sea_kernel.cpp) are exact to round-off.
constexpr double kGridPhase = 0.1;
// The interpolated kinematics' steps (sea_knots.hpp): k_max times the anchor grid's, and
// omega_max times the knots'.
constexpr double kKnotGridPhase = 0.025;
constexpr double kKnotTimePhase = 0.2;

}  // namespace

IrregularSea::IrregularSea(std::vector<WaveComponent> components, double depth_m, double ramp_s, WaveKinematics rule,
                           bool interpolate)
    : components_(std::move(components)), depth_m_(depth_m), ramp_s_(ramp_s), rule_(rule), interpolate_(interpolate) {
  double kMax_rad_m = 0.0, omegaMax_rad_s = 0.0;
  for (const WaveComponent& c : components_) {
    const double bottom = std::exp(-2.0 * c.k_rad_m * depth_m_);
    amplitude_m_.push_back(c.amplitude_m);
    k_.push_back(c.k_rad_m);
    cosDirection_.push_back(std::cos(c.direction_rad));
    sinDirection_.push_back(std::sin(c.direction_rad));
    kx_.push_back(c.k_rad_m * cosDirection_.back());
    ky_.push_back(c.k_rad_m * sinDirection_.back());
    bottom_.push_back(bottom);
    // cosh(k(h - Z)) / sinh(kh) = e^{-kZ} (1 + e^{-2k(h - Z)}) / (1 - e^{-2kh}) (see Ocean's depthDecay)
    velocityScale_.push_back(c.amplitude_m * c.omega_rad_s / (1.0 - bottom));
    accelerationScale_.push_back(c.amplitude_m * c.omega_rad_s * c.omega_rad_s / (1.0 - bottom));
    // p_d / rho = (omega^2 / k) a cosh(k(h - Z')) / sinh(kh) cos psi (see motion())
    pressureScale_.push_back(c.k_rad_m > 0.0 ? accelerationScale_.back() / c.k_rad_m : 0.0);
    phase_rad_.push_back(c.phase_rad);
    omega_.push_back(c.omega_rad_s);
    kMax_rad_m = std::max(kMax_rad_m, c.k_rad_m);
    omegaMax_rad_s = std::max(omegaMax_rad_s, c.omega_rad_s);
  }
  // Padding for the kernel's lanes: zero amplitude and wave number, which add exactly nothing.
  const size_t padded = seaLanesPadded(components_.size());
  for (auto* field : {&amplitude_m_, &k_, &kx_, &ky_, &velocityScale_, &cosDirection_, &sinDirection_, &bottom_,
                      &omega_, &accelerationScale_, &pressureScale_, &phase_rad_})
    field->resize(padded, 0.0);
  gridStep_m_ = kMax_rad_m > 0.0 ? kGridPhase / kMax_rad_m : 1.0;
  knotGridStep_m_ = kMax_rad_m > 0.0 ? kKnotGridPhase / kMax_rad_m : 1.0;
  knotStep_s_ = omegaMax_rad_s > 0.0 ? kKnotTimePhase / omegaMax_rad_s : 1.0;
}

double IrregularSea::significantHeight_m() const { return 4.0 * std::sqrt(componentsM0_m2(components_)); }

namespace {
const WaveComponent* largest(const std::vector<WaveComponent>& components) {
  const auto it = std::max_element(components.begin(), components.end(), [](const auto& a, const auto& b) {
    return a.amplitude_m < b.amplitude_m;
  });
  return it == components.end() ? nullptr : &*it;
}
}  // namespace

double IrregularSea::peakPeriod_s() const {
  const WaveComponent* peak = largest(components_);
  return peak ? 2.0 * std::numbers::pi / peak->omega_rad_s : 0.0;
}

double IrregularSea::peakWavenumber_rad_m() const {
  const WaveComponent* peak = largest(components_);
  return peak ? peak->k_rad_m : 0.0;
}

// The regular wave's ramp (MODEL.md eq. 31-32 notes), applied to every component.
double IrregularSea::rampFactor(double t_s) const { return startupRamp(t_s, ramp_s_); }

// Called on every right-hand side (the buoy's draft): the phases go through sinCosMany in
// blocks on the stack, with no allocation; the sum keeps the components' order.
double IrregularSea::elevation_m(double x_m, double y_m, double t_s) const {
  constexpr size_t kBlock = 64;
  std::array<double, kBlock> phase, sinPsi, cosPsi;
  double eta_m = 0.0;
  for (size_t start = 0; start < components_.size(); start += kBlock) {
    const size_t count = std::min(kBlock, components_.size() - start);
    for (size_t i = 0; i < count; ++i) {
      const size_t j = start + i;
      phase[i] = kx_[j] * x_m + ky_[j] * y_m - components_[j].omega_rad_s * t_s + components_[j].phase_rad;
    }
    sinCosMany(phase.data(), count, sinPsi.data(), cosPsi.data());
    for (size_t i = 0; i < count; ++i) eta_m += components_[start + i].amplitude_m * cosPsi[i];
  }
  return rampFactor(t_s) * eta_m;
}

// MODEL.md "Irregular seas": Wheeler stretching maps the instantaneous surface Z = -eta to
// Z' = 0 and keeps the seabed at Z' = h; the clamp rule is the regular wave's max(Z, 0).
double IrregularSea::kinematicDepth_m(double z_m, double elevation_m) const {
  const double stretched_m =
      rule_ == WaveKinematics::Wheeler ? depth_m_ * (z_m + elevation_m) / (depth_m_ + elevation_m) : z_m;
  return std::clamp(stretched_m, 0.0, depth_m_);
}

// Component j at a point: its phase psi_j and the depth factors cosh(k(h - Z'))/sinh(kh)
// and sinh(k(h - Z'))/sinh(kh) (as Ocean's depthDecay: decaying exponentials only).
IrregularSea::ComponentAt IrregularSea::componentAt(size_t j, const Vec3& position_m, double depth_m,
                                                    double t_s) const {
  const WaveComponent& c = components_[j];
  const double psi = kx_[j] * position_m.x() + ky_[j] * position_m.y() - c.omega_rad_s * t_s + c.phase_rad;
  const double scale = std::exp(-k_[j] * depth_m) / (1.0 - bottom_[j]);
  const double reflect = std::exp(-2.0 * k_[j] * (depth_m_ - depth_m));
  return {psi, scale * (1.0 + reflect), scale * (1.0 - reflect)};
}

// eq. 32 differentiated in time, summed over the components (each along its own theta_j).
Vec3 IrregularSea::velocity_m_s(const Vec3& position_m, double t_s) const {
  const double depth_m = kinematicDepth_m(position_m.z(), elevation_m(position_m.x(), position_m.y(), t_s));
  Vec3 velocity = Vec3::Zero();
  for (size_t j = 0; j < components_.size(); ++j) {
    const ComponentAt at = componentAt(j, position_m, depth_m, t_s);
    const double aw = components_[j].amplitude_m * components_[j].omega_rad_s;
    const double horizontal = aw * at.horizontal * std::cos(at.psi);
    velocity += Vec3(horizontal * cosDirection_[j], horizontal * sinDirection_[j], -aw * at.vertical * std::sin(at.psi));
  }
  return rampFactor(t_s) * velocity;
}

// eq. 32 differentiated once more in time (the ramp's slow change left out), and the dynamic
// pressure p_d / rho = g a cosh(k(h - Z')) / cosh(kh) cos psi = (omega^2 / k) a x the horizontal
// decay cos psi, by the dispersion relation omega^2 = g k tanh(kh); Z' stretched as the velocity.
IrregularSea::Motion IrregularSea::motion(const Vec3& position_m, double t_s) const {
  const double depth_m = kinematicDepth_m(position_m.z(), elevation_m(position_m.x(), position_m.y(), t_s));
  Motion motion;
  for (size_t j = 0; j < components_.size(); ++j) {
    const ComponentAt at = componentAt(j, position_m, depth_m, t_s);
    const double a = components_[j].amplitude_m, w = components_[j].omega_rad_s;
    const double cosPsi = std::cos(at.psi), sinPsi = std::sin(at.psi);
    const double horizontalSpeed = a * w * at.horizontal * cosPsi;
    const double horizontalAcceleration = a * w * w * at.horizontal * sinPsi;
    motion.velocity_m_s += Vec3(horizontalSpeed * cosDirection_[j], horizontalSpeed * sinDirection_[j],
                                -a * w * at.vertical * sinPsi);
    motion.acceleration_m_s2 += Vec3(horizontalAcceleration * cosDirection_[j],
                                     horizontalAcceleration * sinDirection_[j], a * w * w * at.vertical * cosPsi);
    motion.pressure_m2_s2 += w * w / k_[j] * a * at.horizontal * cosPsi;
  }
  const double ramp = rampFactor(t_s);
  motion.velocity_m_s *= ramp;
  motion.acceleration_m_s2 *= ramp;
  motion.pressure_m2_s2 *= ramp;
  return motion;
}

void IrregularSea::axisMotions(const Vec3& origin_m, const Vec3& axis, std::span<const double> heights_m, double t_s,
                               double etaRef_m, std::span<Motion> out, SeaAxisScratch& scratch) const {
  const std::size_t points = out.size();
  if (points == 0) return;
  const std::size_t count = k_.size();  // padded
  for (auto* field : {&scratch.angle, &scratch.cosPsi, &scratch.sinPsi, &scratch.decay, &scratch.reflect,
                      &scratch.cosStep, &scratch.sinStep, &scratch.decayStep, &scratch.reflectStep})
    field->resize(count);
  double* angle = scratch.angle.data();
  // Z'(s) = a + b s: Wheeler h (Z + eta) / (h + eta), or Z itself (clamp).
  const bool wheeler = rule_ == WaveKinematics::Wheeler;
  const double stretch = wheeler ? depth_m_ / (depth_m_ + etaRef_m) : 1.0;
  const double a_m = (origin_m.z() + (wheeler ? etaRef_m : 0.0)) * stretch, b = axis.z() * stretch;
  const SeaMotionArrays arrays{velocityScale_.data(), accelerationScale_.data(), pressureScale_.data(),
                               cosDirection_.data(), sinDirection_.data(), count};
  const double ramp = rampFactor(t_s);

  const Vec3 first_m = origin_m + heights_m[0] * axis;
  for (std::size_t j = 0; j < count; ++j) angle[j] = kx_[j] * first_m.x() + ky_[j] * first_m.y() - omega_[j] * t_s + phase_rad_[j];
  sinCosMany(angle, count, scratch.sinPsi.data(), scratch.cosPsi.data());
  double spacing_m = std::numeric_limits<double>::quiet_NaN();  // that of the steps held
  bool depthHeld = false;  // decay and reflect hold the previous point's factors, at heldDepth_m
  double heldDepth_m = 0.0;
  for (std::size_t i = 0; i < points; ++i) {
    if (i > 0) {
      const double ds_m = heights_m[i] - heights_m[i - 1];
      if (!(std::abs(ds_m - spacing_m) <= 1e-12 * std::abs(ds_m))) {
        spacing_m = ds_m;
        for (std::size_t j = 0; j < count; ++j) angle[j] = ds_m * (kx_[j] * axis.x() + ky_[j] * axis.y());
        sinCosMany(angle, count, scratch.sinStep.data(), scratch.cosStep.data());
        for (std::size_t j = 0; j < count; ++j) angle[j] = -k_[j] * b * ds_m;
        expMany(angle, count, scratch.decayStep.data());
        for (std::size_t j = 0; j < count; ++j)  // e^{+2 k b ds}
          scratch.reflectStep[j] = 1.0 / (scratch.decayStep[j] * scratch.decayStep[j]);
      }
      seaRotatePhases(count, scratch.cosStep.data(), scratch.sinStep.data(), scratch.cosPsi.data(),
                      scratch.sinPsi.data());
    }
    const double unclamped_m = a_m + b * heights_m[i];
    const double depth_m = std::clamp(unclamped_m, 0.0, depth_m_);
    const bool interior = depth_m == unclamped_m && depth_m > 0.0 && depth_m < depth_m_;
    if (depthHeld && depth_m == heldDepth_m) {
      // both at one end of the water column: the same factors
    } else if (depthHeld && interior && heldDepth_m > 0.0 && heldDepth_m < depth_m_) {
      seaScale(count, scratch.decayStep.data(), scratch.decay.data());
      seaScale(count, scratch.reflectStep.data(), scratch.reflect.data());
    } else {
      for (std::size_t j = 0; j < count; ++j) angle[j] = -k_[j] * depth_m;
      expMany(angle, count, scratch.decay.data());
      for (std::size_t j = 0; j < count; ++j) angle[j] = -2.0 * k_[j] * (depth_m_ - depth_m);
      expMany(angle, count, scratch.reflect.data());
    }
    depthHeld = true;
    heldDepth_m = depth_m;
    const SeaMotionSums sums = seaMotionSums(arrays, scratch.cosPsi.data(), scratch.sinPsi.data(),
                                             scratch.decay.data(), scratch.reflect.data());
    out[i] = {ramp * sums.velocity_m_s, ramp * sums.acceleration_m_s2, ramp * sums.pressure_m2_s2};
  }
}

// eq. 32 summed: xi along each theta_j, zeta (Z down) = -eta at the surface.
Vec3 IrregularSea::displacement_m(const Vec3& position_m, double t_s) const {
  const double depth_m = std::clamp(position_m.z(), 0.0, depth_m_);
  Vec3 displacement = Vec3::Zero();
  for (size_t j = 0; j < components_.size(); ++j) {
    const ComponentAt at = componentAt(j, position_m, depth_m, t_s);
    const double a = components_[j].amplitude_m;
    const double xi_m = -a * at.horizontal * std::sin(at.psi);
    displacement += Vec3(xi_m * cosDirection_[j], xi_m * sinDirection_[j], -a * at.vertical * std::cos(at.psi));
  }
  return rampFactor(t_s) * displacement;
}

void IrregularSea::timePhases(double t_s, std::vector<double>& scratch, std::vector<double>& cosPhase,
                              std::vector<double>& sinPhase) const {
  scratch.assign(k_.size(), 0.0);  // the padding's phase is 0
  for (size_t j = 0; j < components_.size(); ++j) scratch[j] = components_[j].phase_rad - components_[j].omega_rad_s * t_s;
  cosPhase.resize(k_.size());
  sinPhase.resize(k_.size());
  sinCosMany(scratch.data(), k_.size(), sinPhase.data(), cosPhase.data());
}

SeaComponentArrays IrregularSea::componentArrays() const {
  return {kx_.data(),           ky_.data(),           k_.data(),
          amplitude_m_.data(),  velocityScale_.data(), cosDirection_.data(),
          sinDirection_.data(), k_.size()};
}

void IrregularSea::refreshTime(double t_s, SeaCache& cache) const {
  if (cache.timeValid && cache.time_s == t_s) return;
  timePhases(t_s, cache.phase, cache.timeCos, cache.timeSin);
  cache.time_s = t_s;
  cache.timeValid = true;
}

void IrregularSea::prepareCache(size_t nodes, SeaCache& cache) const {
  const size_t count = k_.size();  // padded
  if (cache.anchors.size() != nodes) {
    cache.anchors.assign(nodes, {});
    for (auto* field : {&cache.cos0, &cache.sin0, &cache.decay0, &cache.reflect0}) field->assign(nodes * count, 0.0);
  }
  for (auto* scratch : {&cache.cosPsi, &cache.sinPsi}) scratch->resize(count);
  cache.phase.resize(count);
}

bool IrregularSea::placeHorizontalAnchor(size_t p, const Vec3& position_m, double step_m, SeaCache& cache) const {
  const size_t count = k_.size();
  SeaCache::NodeAnchor& anchor = cache.anchors[p];
  const long long ix = std::llround(position_m.x() / step_m), iy = std::llround(position_m.y() / step_m);
  if (anchor.horizontalValid && anchor.ix == ix && anchor.iy == iy) return false;
  const double x0 = static_cast<double>(ix) * step_m, y0 = static_cast<double>(iy) * step_m;
  for (size_t j = 0; j < count; ++j) cache.phase[j] = kx_[j] * x0 + ky_[j] * y0;
  sinCosMany(cache.phase.data(), count, cache.sin0.data() + p * count, cache.cos0.data() + p * count);
  anchor = {ix, iy, anchor.iz, true, anchor.depthValid};
  return true;
}

bool IrregularSea::placeDepthAnchor(size_t p, double depth_m, double step_m, SeaCache& cache) const {
  const size_t count = k_.size();
  SeaCache::NodeAnchor& anchor = cache.anchors[p];
  const long long iz = std::llround(depth_m / step_m);
  if (anchor.depthValid && anchor.iz == iz) return false;
  const double z0 = static_cast<double>(iz) * step_m;
  for (size_t j = 0; j < count; ++j) cache.phase[j] = -k_[j] * z0;
  expMany(cache.phase.data(), count, cache.decay0.data() + p * count);
  for (size_t j = 0; j < count; ++j) cache.phase[j] = -2.0 * k_[j] * (depth_m_ - z0);
  expMany(cache.phase.data(), count, cache.reflect0.data() + p * count);
  anchor.iz = iz;
  anchor.depthValid = true;
  return true;
}

void IrregularSea::waterVelocities_m_s(std::span<const Vec3> positions_m, double t_s, std::span<Vec3> velocity_m_s,
                                       SeaCache& cache) const {
  if (interpolate_) return interpolatedVelocities_m_s(positions_m, t_s, velocity_m_s, cache);
  const size_t count = k_.size();  // padded
  const size_t nodes = positions_m.size();
  prepareCache(nodes, cache);
  refreshTime(t_s, cache);
  const SeaComponentArrays arrays = componentArrays();
  const double ramp = rampFactor(t_s);
  const double g = gridStep_m_;
  for (size_t p = 0; p < nodes; ++p) {
    const Vec3& x = positions_m[p];
    placeHorizontalAnchor(p, x, g, cache);
    const SeaCache::NodeAnchor& anchor = cache.anchors[p];
    // Pass 1: cos, sin of psi_j by angle addition (anchor + offset, then the time phase), and eta.
    const double dx = x.x() - static_cast<double>(anchor.ix) * g, dy = x.y() - static_cast<double>(anchor.iy) * g;
    const double eta_m = seaPhasesAndElevation_m(arrays, dx, dy, cache.cos0.data() + p * count,
                                                 cache.sin0.data() + p * count, cache.timeCos.data(),
                                                 cache.timeSin.data(), cache.cosPsi.data(), cache.sinPsi.data());
    // Pass 2: depth factors at the kinematic depth from the depth anchor; the sums.
    const double depth_m = kinematicDepth_m(x.z(), ramp * eta_m);
    placeDepthAnchor(p, depth_m, g, cache);
    const double dz = depth_m - static_cast<double>(anchor.iz) * g;
    velocity_m_s[p] = ramp * seaVelocitySum_m_s(arrays, dz, cache.decay0.data() + p * count,
                                                cache.reflect0.data() + p * count, cache.cosPsi.data(),
                                                cache.sinPsi.data());
  }
}

void IrregularSea::elevationGrid_m(double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                                   std::span<double> out_m) const {
  const size_t columns = static_cast<size_t>(nx), rows = static_cast<size_t>(ny);
  std::fill(out_m.begin(), out_m.begin() + static_cast<std::ptrdiff_t>(columns * rows), 0.0);
  std::vector<double> cx(columns), sx(columns);
  for (size_t j = 0; j < components_.size(); ++j) {
    const WaveComponent& c = components_[j];
    for (size_t i = 0; i < columns; ++i) {
      const double phase = kx_[j] * (x0_m + static_cast<double>(i) * dx_m);
      cx[i] = c.amplitude_m * std::cos(phase);
      sx[i] = c.amplitude_m * std::sin(phase);
    }
    for (size_t r = 0; r < rows; ++r) {
      const double phase = ky_[j] * (y0_m + static_cast<double>(r) * dy_m) - c.omega_rad_s * t_s + c.phase_rad;
      const double cy = std::cos(phase), sy = std::sin(phase);
      double* row = out_m.data() + r * columns;
      for (size_t i = 0; i < columns; ++i) row[i] += cx[i] * cy - sx[i] * sy;
    }
  }
  const double ramp = rampFactor(t_s);
  for (size_t i = 0; i < columns * rows; ++i) out_m[i] *= ramp;
}

}  // namespace buoysim
