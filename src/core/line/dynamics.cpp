#include "core/line/dynamics.hpp"

#include <algorithm>

#include "core/body/spar_frame.hpp"
#include "core/body/spar_jacobian.hpp"
#include "core/line/buoy_forces.hpp"
#include "core/line/drag.hpp"
#include "core/line/node_inertia.hpp"
#include "core/line/seabed_contact.hpp"
#include "core/model/state.hpp"
#include "core/line/tension_law.hpp"

namespace buoysim {

void computeTensions(const Model& model, const Kinematics& kin, std::span<const double> maxStrain,
                     std::span<double> tension_N) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const ElementLaw element = elementLaw(model, e);
    const StiffnessTension stiffness = stiffnessTension(element, kin.strain[e], maxStrain[e]);
    tension_N[e] = elementTension_N(stiffness, model.damping_Ns[e], kin.strainRate_1_s[e], model.dampingActs[e]);
  }
}

double elementTensionAt_N(const Model& model, double t_s, std::span<const double> y, std::span<const double> maxStrain,
                          int e) {
  const ElementStretch stretch = elementStretch(model, t_s, y, e);
  return elementTension_N(stiffnessTension(elementLaw(model, e), stretch.strain, maxStrain[e]), model.damping_Ns[e],
                          stretch.strainRate_1_s, model.dampingActs[e]);
}

void addTensions(const Kinematics& kin, std::span<const double> tension_N, NodeForces& forces) {
  const int n = static_cast<int>(tension_N.size());
  for (int e = 0; e < n; ++e) {
    const Vec3 f_N = tension_N[e] * kin.tangent[e];
    forces.add(e, f_N);
    forces.add(e + 1, -f_N);
  }
}

Dynamics::Dynamics(const Model& model, const Ocean& ocean)
    : model_(model), ocean_(ocean), lineOcean_(model.def.waves.on_line ? ocean : ocean.withoutWaves()) {
  const int n = model.elementCount();
  kin_.resize(n);
  forces_.resize(n + 1);
  tension_N_.assign(n, 0.0);
  weight_N_.assign(n + 1, Vec3::Zero());
  for (int e = 0; e < n; ++e) {
    weight_N_[e].z() += 0.5 * model.netWeight_N[e];
    weight_N_[e + 1].z() += 0.5 * model.netWeight_N[e];
  }
  for (int i = 0; i <= n; ++i) weight_N_[i].z() += model.clumpNetWeight_N[i];
  if (model.hasSinker) weight_N_[n].z() += model.sinker.netWeight_N;
  forceJacobian_.resize(model.freeNodeCount(), model.firstFreeNode());
  acceleration_m_s2_.assign(n + 1, Vec3::Zero());
}

const NodeForces& Dynamics::netForces(double t_s, std::span<const double> y, std::span<const double> maxStrain) {
  computeKinematics(model_, lineOcean_, t_s, y, kin_);
  computeTensions(model_, kin_, maxStrain, tension_N_);
  std::copy(weight_N_.begin(), weight_N_.end(), forces_.force_N.begin());
  addTensions(kin_, tension_N_, forces_);
  addElementDrag(model_, kin_, forces_);
  addClumpDrag(model_, kin_, forces_);
  // The buoy's draft follows the sea's surface even when the line's drag ignores the waves.
  if (model_.hasSpar) {
    addSeabedContact(model_, kin_, forces_);  // node 0's, were it on the bed, is a pull on the padeye
    draft_m_ = addSparLoads(t_s, y);
  } else {
    draft_m_ = model_.prescribedTop() ? 0.0 : addBuoyForces(model_, ocean_, t_s, kin_, forces_);
    addSeabedContact(model_, kin_, forces_);
  }
  if (model_.hasSinker) {
    const int s = model_.sinkerNode();
    addSinkerContact(model_, sinkerMemory_, sinkerFriction_, kin_.position_m[s], kin_.velocity_m_s[s], forces_);
  }
  for (int i = model_.hasSpar ? 1 : model_.firstFreeNode(); i < model_.freeNodeCount(); ++i)
    acceleration_m_s2_[i] = nodeAcceleration_m_s2(model_, kin_, i, forces_.force_N[i]);
  return forces_;
}

double Dynamics::addSparLoads(double t_s, std::span<const double> y) {
  sparPose_ = buoysim::sparPose(model_.spar, y.subspan(0, SparStateLayout::kSize), kin_.position_m[0],
                                kin_.velocity_m_s[0]);
  sampleSparWater(model_.spar, ocean_, t_s, sparPose_, sparWater_);
  sparLoad_ = buoysim::sparLoad(model_.spar, ocean_, sparWater_, model_.wind, sparPose_);
  sparLinePull_N_ = forces_.force_N[0];
  const SparAcceleration acceleration =
      sparAcceleration(model_.spar, sparPose_, sparLoad_, sparLinePull_N_, model_.nodeMass_kg[0]);
  acceleration_m_s2_[0] = acceleration.padeye_m_s2;
  sparAngleAcceleration_rad_s2_ = acceleration.angles_rad_s2;
  forces_.force_N[0] += sparLoad_.load.head<3>();
  return sparLoad_.waterline_m;
}

// What the line does to the fairlead: its pull on the top node less the node's own (lumped)
// inertia, which the fairlead must supply to move it as prescribed. Only frames ask for it.
Vec3 Dynamics::fairleadForce_N(double t_s) const {
  if (!model_.prescribedTop()) return Vec3::Zero();
  return forces_.force_N[0] - nodeMassMatrix_kg(model_, kin_, 0) * model_.top.at(t_s).acceleration_m_s2;
}

Frame captureFrame(Dynamics& dynamics, double t_s, std::span<const double> y, std::span<const double> maxStrain) {
  dynamics.netForces(t_s, y, maxStrain);
  const Kinematics& kin = dynamics.kinematics();
  Frame frame;
  frame.time_s = t_s;
  const int nodes = static_cast<int>(kin.position_m.size());
  frame.nodeX_m.resize(nodes);
  frame.nodeY_m.resize(nodes);
  frame.nodeZ_m.resize(nodes);
  frame.nodeVelocityX_m_s.resize(nodes);
  frame.nodeVelocityY_m_s.resize(nodes);
  frame.nodeVelocityZ_m_s.resize(nodes);
  for (int i = 0; i < nodes; ++i) {
    frame.nodeX_m[i] = kin.position_m[i].x();
    frame.nodeY_m[i] = kin.position_m[i].y();
    frame.nodeZ_m[i] = kin.position_m[i].z();
    frame.nodeVelocityX_m_s[i] = kin.velocity_m_s[i].x();
    frame.nodeVelocityY_m_s[i] = kin.velocity_m_s[i].y();
    frame.nodeVelocityZ_m_s[i] = kin.velocity_m_s[i].z();
  }
  frame.elementTension_N.assign(dynamics.tension_N().begin(), dynamics.tension_N().end());
  frame.elementStrain = kin.strain;
  frame.buoyDraft_m = dynamics.buoyDraft_m();
  const Vec3 fairlead_N = dynamics.fairleadForce_N(t_s);
  frame.fairleadForce_N = {fairlead_N.x(), fairlead_N.y(), fairlead_N.z()};
  frame.surfaceElevation_m = dynamics.ocean().elevation_m(kin.position_m[0].x(), kin.position_m[0].y(), t_s);
  const Model& model = dynamics.model();
  if (model.hasSpar)
    frame.spar = sparFrame(model.spar, dynamics.ocean(), t_s, dynamics.sparPose(), dynamics.sparLoad());
  if (model.hasSinker) {  // the drag so far: the memory's, and the slide since it was last moved
    const int s = model.sinkerNode();
    const SinkerMemory& memory = dynamics.sinkerMemory();
    const SinkerContact contact =
        sinkerContact(model, memory, kin.position_m[s], kin.velocity_m_s[s], SinkerFriction::Limited);
    frame.sinkerDragDistance_m = sinkerMemoryAfterStep(model, memory, kin.position_m[s], kin.velocity_m_s[s], contact).slid_m;
    frame.sinkerBedForce_N = contact.normal_N;
  }
  return frame;
}

void Dynamics::derivatives(double t_s, std::span<const double> y, std::span<const double> maxStrain,
                           std::span<double> dydt) {
  netForces(t_s, y, maxStrain);
  const int n = model_.freeNodeCount();
  if (model_.hasSpar) {  // the head block: the angles' rates and accelerations
    using L = SparStateLayout;
    for (int c = 0; c < 3; ++c) {
      dydt[c] = y[L::kRates + c];
      dydt[L::kRates + c] = sparAngleAcceleration_rad_s2_[c];
    }
  }
  const std::span<double> line = lineState(model_, dydt);
  if (model_.prescribedTop()) {  // inert rows: the top's state stays where the statics left it
    StateLayout::setPosition(line, 0, StateLayout::velocity(y, 0));
    StateLayout::setVelocity(line, 0, Vec3::Zero());
  }
  for (int i = model_.firstFreeNode(); i < n; ++i) {
    StateLayout::setPosition(line, i, kin_.velocity_m_s[i]);  // d(position)/dt = velocity
    StateLayout::setVelocity(line, i, acceleration_m_s2_[i]);
  }
}

void Dynamics::jacobian(double t_s, std::span<const double> y, std::span<const double> maxStrain,
                        KinematicMatrix& matrix) {
  if (model_.anyDirectionalMass || model_.hasSpar) {
    // The accelerations, for the directional mass's derivative; a spar's pull and the sea at its hull.
    netForces(t_s, y, maxStrain);
  } else {
    computeKinematics(model_, lineOcean_, t_s, y, kin_);
    computeTensions(model_, kin_, maxStrain, tension_N_);
  }
  computeForceJacobian(model_, ocean_, t_s, kin_, maxStrain, tension_N_, forceJacobian_);
  if (model_.hasSinker) {
    const int s = model_.sinkerNode();
    const SinkerContactDerivatives sinker = sinkerContactDerivatives(
        model_, sinkerMemory_, kin_.position_m[s], kin_.velocity_m_s[s], sinkerFriction_);
    forceJacobian_.add(s, s, sinker.byPosition, sinker.byVelocity);
  }
  LinePullDerivatives pull;  // node 0's forces before the line's inertia terms: the pull on a padeye
  if (model_.hasSpar) {
    pull.byPadeyePosition = forceJacobian_.byPosition[1];
    pull.byPadeyeVelocity = forceJacobian_.byVelocity[1];
    pull.byNextPosition = forceJacobian_.byPosition[2];
    pull.byNextVelocity = forceJacobian_.byVelocity[2];
  }
  if (model_.anyDirectionalMass) addDirectionalInertiaDerivatives(model_, kin_, acceleration_m_s2_, forceJacobian_);
  writeAccelerationJacobian(model_, kin_, forceJacobian_, matrix);
  if (model_.hasSpar) {
    const SparStageState state{y.subspan(0, SparStateLayout::kSize), kin_.position_m[0], kin_.velocity_m_s[0],
                               sparLinePull_N_, model_.nodeMass_kg[0]};
    writeSparJacobianRows(model_.spar, ocean_, model_.wind, sparWater_, state, pull, matrix);
  }
}

}  // namespace buoysim
