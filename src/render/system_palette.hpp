// The moored system's colours (linear RGB, alpha), shared by the point buoy's and the spar's
// drawings (system_mesh.cpp, spar_mesh.cpp).
#pragma once

#include <Eigen/Core>

namespace buoysim::palette {

inline const Eigen::Vector4f kHullYellow(0.96f, 0.74f, 0.10f, 1.0f);  // a special mark's yellow
inline const Eigen::Vector4f kDarkGrey(0.16f, 0.17f, 0.19f, 1.0f);    // masts, a spar's tail, fittings
inline const Eigen::Vector4f kLightOn(1.00f, 0.93f, 0.45f, 1.0f);
inline const Eigen::Vector4f kLightOff(0.45f, 0.42f, 0.30f, 1.0f);

}  // namespace buoysim::palette
