// Drag loading functions of a cable element (eq. 15-18; Folb & Nelligan), as functions of
// the angle theta in [0, pi/2] between the element and the relative water velocity.
#pragma once

namespace buoysim {

// Normal loading f_p, from cos(theta) and sin(theta) (no trigonometric calls).
double normalLoading(double cosTheta, double sinTheta);
// Tangential loading f_q(theta), clamped at zero (the fit dips to -7e-5 at pi/2).
double tangentialLoading(double theta_rad);

// Their derivatives by theta: df_p/dtheta from cos and sin, df_q/dtheta (0 where f_q is clamped).
double normalLoadingSlope(double cosTheta, double sinTheta);
double tangentialLoadingSlope(double theta_rad);

}  // namespace buoysim
