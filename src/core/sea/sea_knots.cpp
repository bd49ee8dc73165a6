// IrregularSea's interpolated kinematics (sea_knots.hpp): knots at anchors near the nodes,
// Hermite in time, a first-order Taylor step in space.
#include "core/sea/sea_knots.hpp"

#include <algorithm>
#include <cmath>

#include "core/sea/irregular_sea.hpp"
#include "core/sea/sea_kernel.hpp"
#include "core/sea/simd/vector_trig.hpp"

#include "core/sea/simd/instruction_clones.hpp"

namespace buoysim {

namespace {

// What a knot sums, per component j (psi_j at the anchor and knot time; S_j, V_j the
// horizontal and vertical velocity amplitudes at the anchor's depth, dS/dZ' = -k V and
// dV/dZ' = -k S): eta = a cos psi, u_h = S cos psi along theta_j, u_z = -V sin psi, their time
// derivatives (d psi / dt = -omega) and their gradients (d psi / dx = k_x, d psi / dy = k_y).
enum Sum : int {
  kEta, kEtaRate, kEtaX, kEtaY,
  kUx, kUy, kUz, kUxRate, kUyRate, kUzRate,
  kGxx, kGxy, kGxz, kGyx, kGyy, kGyz, kGzx, kGzy, kGzz,
  kSums
};

struct KnotInputs {
  const SeaComponentArrays* sea;
  const double* omega;
  const double *cos0, *sin0, *decay0, *reflect0, *timeCos, *timeSin;
};

BUOYSIM_CLONES
void knotSums(const KnotInputs& in, double (&total)[kSums]) {
  const SeaComponentArrays& sea = *in.sea;
  double lanes[kSums][kSeaLanes] = {};
  for (std::size_t block = 0; block < sea.count; block += kSeaLanes) {
    for (std::size_t lane = 0; lane < kSeaLanes; ++lane) {
      const std::size_t j = block + lane;
      const double cp = in.cos0[j] * in.timeCos[j] - in.sin0[j] * in.timeSin[j];
      const double sp = in.sin0[j] * in.timeCos[j] + in.cos0[j] * in.timeSin[j];
      const double a = sea.amplitude_m[j], w = in.omega[j], kx = sea.kx[j], ky = sea.ky[j], k = sea.k[j];
      const double scaled = sea.velocityScale[j] * in.decay0[j];
      const double s = scaled * (1.0 + in.reflect0[j]), v = scaled * (1.0 - in.reflect0[j]);
      const double c = sea.cosDirection[j], sn = sea.sinDirection[j];
      lanes[kEta][lane] += a * cp;
      lanes[kEtaRate][lane] += a * w * sp;
      lanes[kEtaX][lane] -= a * kx * sp;
      lanes[kEtaY][lane] -= a * ky * sp;
      const double h = s * cp, hRate = s * w * sp;  // the horizontal speed along theta_j
      const double hx = -s * kx * sp, hy = -s * ky * sp, hz = -k * v * cp;
      const double vz = v * sp, vzRate = -v * w * cp;  // u_z = -vz
      const double vx = v * kx * cp, vy = v * ky * cp, vzz = -k * s * sp;
      lanes[kUx][lane] += h * c;
      lanes[kUy][lane] += h * sn;
      lanes[kUz][lane] -= vz;
      lanes[kUxRate][lane] += hRate * c;
      lanes[kUyRate][lane] += hRate * sn;
      lanes[kUzRate][lane] -= vzRate;
      lanes[kGxx][lane] += hx * c;
      lanes[kGxy][lane] += hy * c;
      lanes[kGxz][lane] += hz * c;
      lanes[kGyx][lane] += hx * sn;
      lanes[kGyy][lane] += hy * sn;
      lanes[kGyz][lane] += hz * sn;
      lanes[kGzx][lane] -= vx;
      lanes[kGzy][lane] -= vy;
      lanes[kGzz][lane] -= vzz;
    }
  }
  for (int q = 0; q < kSums; ++q) {
    const double* l = lanes[q];
    total[q] = ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]));
  }
}

// Cubic Hermite on [0, 1] from the values and the derivatives times the interval.
double hermite(double f0, double d0, double f1, double d1, double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * f0 + (t3 - 2.0 * t2 + tau) * d0 + (3.0 * t2 - 2.0 * t3) * f1 + (t3 - t2) * d1;
}

}  // namespace

const SeaKnotCache::TimePhases& IrregularSea::knotTimePhases(long long k, SeaCache& cache) const {
  for (const auto& phases : cache.knots.times)
    if (phases.valid && phases.k == k) return phases;
  SeaKnotCache::TimePhases& phases = cache.knots.times[cache.knots.nextTime];
  cache.knots.nextTime = (cache.knots.nextTime + 1) % cache.knots.times.size();
  timePhases(static_cast<double>(k) * knotStep_s_, cache.phase, phases.cos, phases.sin);
  phases.k = k;
  phases.valid = true;
  return phases;
}

const SeaKnot& IrregularSea::knotAt(size_t p, long long k, long long keep, SeaCache& cache) const {
  auto& slots = cache.knots.nodes[p].slot;
  for (const SeaKnot& knot : slots)
    if (knot.valid && knot.k == k) return knot;
  SeaKnot& knot = slots[0].valid && slots[0].k == keep ? slots[1] : slots[0];  // keep the pair's other knot
  const size_t count = k_.size();
  const SeaComponentArrays arrays = componentArrays();
  const SeaKnotCache::TimePhases& phases = knotTimePhases(k, cache);
  const KnotInputs inputs{&arrays,
                          omega_.data(),
                          cache.cos0.data() + p * count,
                          cache.sin0.data() + p * count,
                          cache.decay0.data() + p * count,
                          cache.reflect0.data() + p * count,
                          phases.cos.data(),
                          phases.sin.data()};
  double sums[kSums];
  knotSums(inputs, sums);
  knot.k = k;
  knot.valid = true;
  knot.eta_m = sums[kEta];
  knot.etaRate_m_s = sums[kEtaRate];
  knot.etaSlopeX = sums[kEtaX];
  knot.etaSlopeY = sums[kEtaY];
  knot.velocity_m_s = Vec3(sums[kUx], sums[kUy], sums[kUz]);
  knot.acceleration_m_s2 = Vec3(sums[kUxRate], sums[kUyRate], sums[kUzRate]);
  knot.gradient_1_s << sums[kGxx], sums[kGxy], sums[kGxz], sums[kGyx], sums[kGyy], sums[kGyz], sums[kGzx],
      sums[kGzy], sums[kGzz];
  return knot;
}

void IrregularSea::interpolatedVelocities_m_s(std::span<const Vec3> positions_m, double t_s,
                                              std::span<Vec3> velocity_m_s, SeaCache& cache) const {
  const size_t nodes = positions_m.size();
  prepareCache(nodes, cache);
  if (cache.knots.nodes.size() != nodes) cache.knots.nodes.assign(nodes, {});
  const double ramp = rampFactor(t_s);
  const double g = knotGridStep_m_, dt = knotStep_s_;
  const long long k = static_cast<long long>(std::floor(t_s / dt));
  const double tau = t_s / dt - static_cast<double>(k);
  auto invalidate = [&](size_t p) {
    for (SeaKnot& knot : cache.knots.nodes[p].slot) knot.valid = false;
  };
  for (size_t p = 0; p < nodes; ++p) {
    const Vec3& x = positions_m[p];
    if (placeHorizontalAnchor(p, x, g, cache)) invalidate(p);
    // A depth anchor to start from (eta does not depend on it), then the one at the node's
    // kinematic depth, from eta there.
    if (!cache.anchors[p].depthValid && placeDepthAnchor(p, std::clamp(x.z(), 0.0, depth_m_), g, cache)) invalidate(p);
    const SeaCache::NodeAnchor& anchor = cache.anchors[p];
    const double dx = x.x() - static_cast<double>(anchor.ix) * g, dy = x.y() - static_cast<double>(anchor.iy) * g;
    const SeaKnot* lower = &knotAt(p, k, k + 1, cache);
    const SeaKnot* upper = &knotAt(p, k + 1, k, cache);
    const double eta_m = hermite(lower->eta_m, dt * lower->etaRate_m_s, upper->eta_m, dt * upper->etaRate_m_s, tau) +
                         ((1.0 - tau) * lower->etaSlopeX + tau * upper->etaSlopeX) * dx +
                         ((1.0 - tau) * lower->etaSlopeY + tau * upper->etaSlopeY) * dy;
    const double depth_m = kinematicDepth_m(x.z(), ramp * eta_m);
    if (placeDepthAnchor(p, depth_m, g, cache)) {
      invalidate(p);
      lower = &knotAt(p, k, k + 1, cache);
      upper = &knotAt(p, k + 1, k, cache);
    }
    const Vec3 offset(dx, dy, depth_m - static_cast<double>(anchor.iz) * g);
    Vec3 u;
    for (int i = 0; i < 3; ++i)
      u[i] = hermite(lower->velocity_m_s[i], dt * lower->acceleration_m_s2[i], upper->velocity_m_s[i],
                     dt * upper->acceleration_m_s2[i], tau);
    const Eigen::Matrix3d gradient = (1.0 - tau) * lower->gradient_1_s + tau * upper->gradient_1_s;
    velocity_m_s[p] = ramp * (u + gradient * offset);
  }
}

}  // namespace buoysim
