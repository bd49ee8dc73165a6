// A spar's equations of motion about its padeye P (MODEL.md "The buoy as a rigid body"):
//   (M_rb + A + m_0 [I 0; 0 0]) [a_P; domega/dt] = Q + [F_line; 0] - [m omega x (omega x c); omega x I_P omega]
// with c = (s_G - s_P) e the centre of mass from the padeye, I_P = I_G + m (|c|^2 I - c c^T),
// I_G = I_t (I - e e^T) + I_a e e^T, M_rb = [m I, -m [c]x; m [c]x, I_P] (Newton-Euler about a
// point of the body), A the water's added mass and Q its loads (spar_loads.hpp), F_line the
// line's pull on its node 0 at the padeye and m_0 that node's lumped mass. The angles' second
// derivatives follow from domega/dt = W d2(angles)/dt2 + dW/dt d(angles)/dt (spar_pose.hpp).
#pragma once

#include "core/body/spar_loads.hpp"

namespace buoysim {

struct SparAcceleration {
  Vec3 padeye_m_s2 = Vec3::Zero();
  Vec3 angular_rad_s2 = Vec3::Zero();  // domega/dt
  Vec3 angles_rad_s2 = Vec3::Zero();   // d2(roll, pitch, yaw)/dt2
};

// The rigid body's own mass matrix about the padeye.
Mat6 sparRigidMass(const SparModel& spar, const SparPose& pose);

SparAcceleration sparAcceleration(const SparModel& spar, const SparPose& pose, const SparLoad& load,
                                  const Vec3& lineForce_N, double lineNodeMass_kg);

// How the accelerations answer the line's pull, which enters the equations linearly: the
// padeye's (rows 0-2) and the angles' second derivatives (rows 3-5) by F_line, the first three
// columns of the mass matrix's inverse with the angular rows through W^-1.
Eigen::Matrix<double, 6, 3> sparAccelerationByLinePull(const SparModel& spar, const SparPose& pose,
                                                       const SparLoad& load, double lineNodeMass_kg);

// The rigid body's kinetic energy (J), the water's added mass excluded.
double sparKineticEnergy_J(const SparModel& spar, const SparPose& pose);

}  // namespace buoysim
