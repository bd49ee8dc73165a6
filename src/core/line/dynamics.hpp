// The right-hand side f(t, y) of the lumped-mass line (eq. 1-2) as a pipeline of stages:
//   kinematics -> tension -> drag -> weight/buoyancy -> buoy -> seabed -> accelerations.
// A spar buoy (core/body) takes the point buoy's stage: its loads and its equations of motion
// with the line's pull on its padeye, node 0, whose acceleration and the attitude's are its.
// One Dynamics per run (it owns scratch buffers): not shared between threads.
#pragma once

#include <span>
#include <vector>

#include "core/body/spar_motion.hpp"
#include "core/frame.hpp"
#include "core/line/jacobian.hpp"
#include "core/solver/kinematic_matrix.hpp"
#include "core/line/kinematics.hpp"
#include "core/model/model.hpp"
#include "core/line/node_forces.hpp"
#include "core/line/sinker_contact.hpp"
#include "core/sea/ocean.hpp"

namespace buoysim {

class Dynamics {
 public:
  // ocean: the model's own for dynamics, or model.ocean.withoutWaves() for statics.
  Dynamics(const Model& model, const Ocean& ocean);

  // dy/dt with the rope's strain memory frozen at maxStrain.
  void derivatives(double t_s, std::span<const double> y, std::span<const double> maxStrain, std::span<double> dydt);

  // The v rows of d(dy/dt)/dy at the same point, analytically (jacobian.hpp), into a
  // zeroed KinematicMatrix of the state's nodes (k = 3); a spar's rows (its head block's and
  // its padeye's, node 0) as spar_jacobian.hpp says, with the sea at its hull held.
  void jacobian(double t_s, std::span<const double> y, std::span<const double> maxStrain, KinematicMatrix& matrix);

  // Net force on every node (N), inertia excluded; node n holds the load on the anchor. With a
  // spar, node 0's is the line's pull and the spar's own loads (its inertia excluded).
  const NodeForces& netForces(double t_s, std::span<const double> y, std::span<const double> maxStrain);

  // Results of the last evaluation.
  const Kinematics& kinematics() const { return kin_; }
  std::span<const double> tension_N() const { return tension_N_; }
  double buoyDraft_m() const { return draft_m_; }  // a spar's: the axis's wet length
  // A spar's pose and loads at the last netForces (hasSpar only).
  const SparPose& sparPose() const { return sparPose_; }
  const SparLoad& sparLoad() const { return sparLoad_; }
  // A prescribed top: the line's load on the fairlead (N, Z down) at the state of the last
  // netForces (at t_s), its pull on the top node less that node's inertia; zero for a buoy.
  Vec3 fairleadForce_N(double t_s) const;
  const Model& model() const { return model_; }
  const Ocean& ocean() const { return ocean_; }

  // A sinker's friction history for the evaluations that follow (simulation.cpp keeps it),
  // and whether its friction is limited to mu N (dynamics) or not (statics).
  void setSinkerMemory(const SinkerMemory& memory) { sinkerMemory_ = memory; }
  const SinkerMemory& sinkerMemory() const { return sinkerMemory_; }
  void setSinkerFriction(SinkerFriction friction) { sinkerFriction_ = friction; }

 private:
  const Model& model_;
  Ocean ocean_;
  Ocean lineOcean_;  // what the line's drag sees: ocean_, or its current alone (waves.on_line false)
  Kinematics kin_;
  NodeForces forces_;
  std::vector<double> tension_N_;
  std::vector<Vec3> weight_N_;  // constant (W - B) per node, +Z down (eq. 22-24)
  ForceJacobian forceJacobian_;
  std::vector<Vec3> acceleration_m_s2_;  // per free node of the last netForces (M a = F)
  double draft_m_ = 0.0;
  SparPose sparPose_;
  SparWater sparWater_;  // the sea at the hull, sampled by netForces
  SparLoad sparLoad_;
  Vec3 sparLinePull_N_ = Vec3::Zero();  // the line's pull on the padeye at the last netForces
  Vec3 sparAngleAcceleration_rad_s2_ = Vec3::Zero();
  SinkerMemory sinkerMemory_;
  SinkerFriction sinkerFriction_ = SinkerFriction::Limited;

  // The spar's stage of netForces: its loads onto node 0, and the accelerations of node 0 and
  // of the attitude from its equations of motion. Returns the axis's wet length.
  double addSparLoads(double t_s, std::span<const double> y);
};

// Evaluates the dynamics at (t, y) and records the result as a Frame.
Frame captureFrame(Dynamics& dynamics, double t_s, std::span<const double> y, std::span<const double> maxStrain);

// tension: (model, kinematics, maxStrain) -> element tensions T_K + T_D   [eq. 3-14]
void computeTensions(const Model& model, const Kinematics& kin, std::span<const double> maxStrain,
                     std::span<double> tension_N);

// Element e's tension max(0, T_K + T_D) at (t_s, y) with the memory maxStrain (eq. 3-14), from
// its two ends alone: the number a frame at (t_s, y) gives it, for a few elements at every step.
double elementTensionAt_N(const Model& model, double t_s, std::span<const double> y, std::span<const double> maxStrain,
                          int e);

// Adds each element's tension to its nodes: pulls node e towards e+1 and back (eq. 1-2).
void addTensions(const Kinematics& kin, std::span<const double> tension_N, NodeForces& forces);

}  // namespace buoysim
