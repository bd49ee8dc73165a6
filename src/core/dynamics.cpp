#include "dynamics.hpp"

#include "buoy_forces.hpp"
#include "drag.hpp"
#include "state.hpp"
#include "tension_law.hpp"

namespace buoysim {

void computeTensions(const Model& model, const Kinematics& kin, std::span<const double> maxStrain,
                     std::span<double> tension_N) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const ElementLaw element{model.law[e], model.breakingStrength_N[e], model.axialStiffness_N[e]};
    const StiffnessTension stiffness = stiffnessTension(element, kin.strain[e], maxStrain[e]);
    tension_N[e] = elementTension_N(stiffness, model.damping_Ns[e], kin.strainRate_1_s[e]);
  }
}

void addTensions(const Kinematics& kin, std::span<const double> tension_N, NodeForces& forces) {
  const int n = static_cast<int>(tension_N.size());
  for (int e = 0; e < n; ++e) {
    const double fx = tension_N[e] * kin.tx[e];
    const double fz = tension_N[e] * kin.tz[e];
    forces.add(e, fx, fz);
    forces.add(e + 1, -fx, -fz);
  }
}

void addSeabedContact(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const double depth_m = model.anchor_m.z;
  const int n = model.elementCount();
  for (int i = 0; i < n; ++i)
    if (kin.z_m[i] > depth_m) forces.z_N[i] -= model.seabedStiffness_N_m * (kin.z_m[i] - depth_m);
}

Dynamics::Dynamics(const Model& model, const Ocean& ocean) : model_(model), ocean_(ocean) {
  const int n = model.elementCount();
  kin_.resize(n);
  forces_.resize(n + 1);
  tension_N_.assign(n, 0.0);
  weight_N_.assign(n + 1, 0.0);
  for (int e = 0; e < n; ++e) {
    weight_N_[e] += 0.5 * model.netWeight_N[e];
    weight_N_[e + 1] += 0.5 * model.netWeight_N[e];
  }
  for (int i = 0; i <= n; ++i) weight_N_[i] += model.clumpNetWeight_N[i];
}

const NodeForces& Dynamics::netForces(double t_s, std::span<const double> y, std::span<const double> maxStrain) {
  computeKinematics(model_, ocean_, t_s, y, kin_);
  computeTensions(model_, kin_, maxStrain, tension_N_);
  std::fill(forces_.x_N.begin(), forces_.x_N.end(), 0.0);
  std::copy(weight_N_.begin(), weight_N_.end(), forces_.z_N.begin());
  addTensions(kin_, tension_N_, forces_);
  addElementDrag(model_, kin_, forces_);
  addClumpDrag(model_, kin_, forces_);
  draft_m_ = addBuoyForces(model_, ocean_, t_s, kin_, forces_);
  addSeabedContact(model_, kin_, forces_);
  return forces_;
}

Frame captureFrame(Dynamics& dynamics, double t_s, std::span<const double> y, std::span<const double> maxStrain) {
  dynamics.netForces(t_s, y, maxStrain);
  const Kinematics& kin = dynamics.kinematics();
  Frame frame;
  frame.time_s = t_s;
  frame.nodeX_m = kin.x_m;
  frame.nodeZ_m = kin.z_m;
  frame.elementTension_N.assign(dynamics.tension_N().begin(), dynamics.tension_N().end());
  frame.elementStrain = kin.strain;
  frame.buoyVelocityX_m_s = kin.vx_m_s[0];
  frame.buoyVelocityZ_m_s = kin.vz_m_s[0];
  frame.buoyDraft_m = dynamics.buoyDraft_m();
  frame.surfaceElevation_m = dynamics.ocean().elevation_m(kin.x_m[0], t_s);
  return frame;
}

void Dynamics::derivatives(double t_s, std::span<const double> y, std::span<const double> maxStrain,
                           std::span<double> dydt) {
  const NodeForces& forces = netForces(t_s, y, maxStrain);
  using L = StateLayout;
  const int n = model_.elementCount();
  for (int i = 0; i < n; ++i) {
    double* rate = &dydt[L::kPerNode * i];
    const double inverseMass = 1.0 / model_.nodeMass_kg[i];
    rate[L::kX] = kin_.vx_m_s[i];
    rate[L::kZ] = kin_.vz_m_s[i];
    rate[L::kVX] = forces.x_N[i] * inverseMass;
    rate[L::kVZ] = forces.z_N[i] * inverseMass;
  }
}

}  // namespace buoysim
