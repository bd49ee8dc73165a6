#include "core/line/loading_functions.hpp"

namespace buoysim {

// f_p = 0.5 - 0.1 cos(t) + 0.1 sin(t) - 0.4 cos(2t) - 0.011 sin(2t)  (f_p(0) = 0, f_p(pi/2) = 1)
double normalLoading(double cosTheta, double sinTheta) {
  const double cos2 = cosTheta * cosTheta - sinTheta * sinTheta;
  const double sin2 = 2.0 * sinTheta * cosTheta;
  return 0.5 - 0.1 * cosTheta + 0.1 * sinTheta - 0.4 * cos2 - 0.011 * sin2;
}

// f_q = 0.01 (2.008 - 0.3858 t + 1.9159 t^2 - 4.1615 t^3 + 3.5064 t^4 - 1.1873 t^5)
double tangentialLoading(double theta_rad) {
  const double t = theta_rad;
  const double f = 0.01 * (2.008 + t * (-0.3858 + t * (1.9159 + t * (-4.1615 + t * (3.5064 + t * -1.1873)))));
  return f > 0.0 ? f : 0.0;
}

// df_p/dt = 0.1 sin(t) + 0.1 cos(t) + 0.8 sin(2t) - 0.022 cos(2t)
double normalLoadingSlope(double cosTheta, double sinTheta) {
  const double cos2 = cosTheta * cosTheta - sinTheta * sinTheta;
  const double sin2 = 2.0 * sinTheta * cosTheta;
  return 0.1 * sinTheta + 0.1 * cosTheta + 0.8 * sin2 - 0.022 * cos2;
}

double tangentialLoadingSlope(double theta_rad) {
  if (!(tangentialLoading(theta_rad) > 0.0)) return 0.0;
  const double t = theta_rad;
  return 0.01 * (-0.3858 + t * (2.0 * 1.9159 + t * (3.0 * -4.1615 + t * (4.0 * 3.5064 + t * 5.0 * -1.1873))));
}

}  // namespace buoysim
