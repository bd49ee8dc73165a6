#include "core/sea/sea_kernel.hpp"

#include "core/sea/simd/instruction_clones.hpp"

namespace buoysim {

namespace {

// Taylor coefficients 1/n!, as products (a division per term would dominate the cost).
constexpr double kInverseFactorial[] = {1.0,        1.0,         1.0 / 2.0,     1.0 / 6.0,      1.0 / 24.0,
                                        1.0 / 120.0, 1.0 / 720.0, 1.0 / 5040.0, 1.0 / 40320.0, 1.0 / 362880.0};

// The even and odd parts of the series of cos d (to d^8) and sin d (to d^9), or of cosh d and
// sinh d. The anchors are the nearest points of a grid of step 0.1 / k_max, so |d| <= 0.1 / 2
// in depth and <= 0.1 sqrt(2) / 2 horizontally: the remainders, d^10 / 10! < 1e-18 and
// d^11 / 11! < 1e-19 d, lie below the last bit. Plain polynomials, so the loops vectorise.
inline double evenSeries(double d2, double sign) {
  const double* f = kInverseFactorial;
  return f[0] + sign * d2 * (f[2] + sign * d2 * (f[4] + sign * d2 * (f[6] + sign * d2 * f[8])));
}
inline double oddSeries(double d, double d2, double sign) {
  const double* f = kInverseFactorial;
  return d * (f[1] + sign * d2 * (f[3] + sign * d2 * (f[5] + sign * d2 * (f[7] + sign * d2 * f[9]))));
}

// The lanes added in one fixed order (pairwise).
inline double laneTotal(const double (&lane)[kSeaLanes]) {
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

}  // namespace

BUOYSIM_CLONES
double seaPhasesAndElevation_m(const SeaComponentArrays& sea, double dx_m, double dy_m, const double* cos0,
                               const double* sin0, const double* timeCos, const double* timeSin, double* cosPsi,
                               double* sinPsi) {
  double eta[kSeaLanes] = {};
  for (std::size_t block = 0; block < sea.count; block += kSeaLanes) {
    BUOYSIM_INDEPENDENT_ITERATIONS
    for (std::size_t lane = 0; lane < kSeaLanes; ++lane) {
      const std::size_t j = block + lane;
      const double d = sea.kx[j] * dx_m + sea.ky[j] * dy_m;
      const double d2 = d * d;
      const double c = evenSeries(d2, -1.0), s = oddSeries(d, d2, -1.0);
      const double cs = cos0[j] * c - sin0[j] * s;  // cos, sin of k_j . X
      const double ss = sin0[j] * c + cos0[j] * s;
      const double cp = cs * timeCos[j] - ss * timeSin[j];
      cosPsi[j] = cp;
      sinPsi[j] = ss * timeCos[j] + cs * timeSin[j];
      eta[lane] += sea.amplitude_m[j] * cp;
    }
  }
  return laneTotal(eta);
}

BUOYSIM_CLONES
Vec3 seaVelocitySum_m_s(const SeaComponentArrays& sea, double dz_m, const double* decay0, const double* reflect0,
                        const double* cosPsi, const double* sinPsi) {
  double ux[kSeaLanes] = {}, uy[kSeaLanes] = {}, uz[kSeaLanes] = {};
  for (std::size_t block = 0; block < sea.count; block += kSeaLanes) {
    BUOYSIM_INDEPENDENT_ITERATIONS
    for (std::size_t lane = 0; lane < kSeaLanes; ++lane) {
      const std::size_t j = block + lane;
      // e^{-k dz} and e^{+k dz} from the even and odd parts of one series; cosh(k(h - Z'))
      // / sinh(kh) = e^{-kZ'} (1 + e^{-2k(h - Z')}) / (1 - e^{-2kh}), and sinh likewise.
      const double d = sea.k[j] * dz_m, d2 = d * d;
      const double even = evenSeries(d2, 1.0), odd = oddSeries(d, d2, 1.0);
      const double decay = decay0[j] * (even - odd);
      const double grow = even + odd;
      const double reflect = reflect0[j] * grow * grow;
      const double horizontal = sea.velocityScale[j] * decay * (1.0 + reflect) * cosPsi[j];
      const double vertical = sea.velocityScale[j] * decay * (1.0 - reflect) * sinPsi[j];
      ux[lane] += horizontal * sea.cosDirection[j];
      uy[lane] += horizontal * sea.sinDirection[j];
      uz[lane] -= vertical;
    }
  }
  return Vec3(laneTotal(ux), laneTotal(uy), laneTotal(uz));
}

BUOYSIM_CLONES
SeaMotionSums seaMotionSums(const SeaMotionArrays& sea, const double* cosPsi, const double* sinPsi, const double* decay,
                            const double* reflect) {
  double ux[kSeaLanes] = {}, uy[kSeaLanes] = {}, uz[kSeaLanes] = {};
  double ax[kSeaLanes] = {}, ay[kSeaLanes] = {}, az[kSeaLanes] = {}, p[kSeaLanes] = {};
  for (std::size_t block = 0; block < sea.count; block += kSeaLanes) {
    BUOYSIM_INDEPENDENT_ITERATIONS
    for (std::size_t lane = 0; lane < kSeaLanes; ++lane) {
      const std::size_t j = block + lane;
      const double horizontal = decay[j] * (1.0 + reflect[j]), vertical = decay[j] * (1.0 - reflect[j]);
      const double speed = sea.velocityScale[j] * horizontal * cosPsi[j];
      const double acceleration = sea.accelerationScale[j] * horizontal * sinPsi[j];
      ux[lane] += speed * sea.cosDirection[j];
      uy[lane] += speed * sea.sinDirection[j];
      uz[lane] -= sea.velocityScale[j] * vertical * sinPsi[j];
      ax[lane] += acceleration * sea.cosDirection[j];
      ay[lane] += acceleration * sea.sinDirection[j];
      az[lane] += sea.accelerationScale[j] * vertical * cosPsi[j];
      p[lane] += sea.pressureScale[j] * horizontal * cosPsi[j];
    }
  }
  return {Vec3(laneTotal(ux), laneTotal(uy), laneTotal(uz)), Vec3(laneTotal(ax), laneTotal(ay), laneTotal(az)),
          laneTotal(p)};
}

BUOYSIM_CLONES
void seaRotatePhases(std::size_t count, const double* cosStep, const double* sinStep, double* cosPsi, double* sinPsi) {
  BUOYSIM_INDEPENDENT_ITERATIONS
  for (std::size_t j = 0; j < count; ++j) {
    const double c = cosPsi[j] * cosStep[j] - sinPsi[j] * sinStep[j];
    sinPsi[j] = sinPsi[j] * cosStep[j] + cosPsi[j] * sinStep[j];
    cosPsi[j] = c;
  }
}

BUOYSIM_CLONES
void seaScale(std::size_t count, const double* factor, double* values) {
  BUOYSIM_INDEPENDENT_ITERATIONS
  for (std::size_t j = 0; j < count; ++j) values[j] *= factor[j];
}

}  // namespace buoysim
