// The built, read-only model: the line discretised into elements and nodes, with every
// per-element and per-node constant the right-hand side needs precomputed. Built once
// from a validated ModelDef; never changed afterwards (the mutable part is State).
//
// Numbering: element e (0-based, e = 0..n-1) joins node e to node e+1. Node 0 is the buoy
// (the paper's node 1), node n the anchor fixed at (0, 0, h), or the sinker, which is free.
// Free nodes: 0..n-1, and n with a sinker.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/model_def.hpp"
#include "core/model/model_validation.hpp"
#include "core/sea/ocean.hpp"
#include "core/model/top_motion.hpp"
#include "core/body/spar_model.hpp"
#include "core/sea/wind.hpp"

namespace buoysim {

// Thrown by Model's constructor when the def fails validateModelDef.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(std::vector<DefIssue> issues);
  const std::vector<DefIssue>& issues() const { return issues_; }

 private:
  std::vector<DefIssue> issues_;
};

struct BuoyModel {
  double mass_kg = 0.0;
  double addedMass_kg = 0.0;
  double diameter_m = 0.0;
  double height_m = 0.0;
  double mastHeight_m = 0.0;
  double waterplaneArea_m2 = 0.0;  // A_wp = pi D_b^2 / 4
  double buoyancyCoeff_N_m = 0.0;  // B_Z = rho g A_wp (eq. 25)
  double dragX = 0.0;
  double dragZ = 0.0;
};

// A sinker at node n (AnchorDef): a block on the seabed with its submerged weight, its own
// contact spring and damping under its footprint, and friction that holds it until the pull
// reaches mu N (sinker_contact.hpp).
struct SinkerModel {
  double mass_kg = 0.0;
  double netWeight_N = 0.0;            // (1 - 1/sigma) m g, +Z down
  double dragFactor_kg_m = 0.0;        // 1/2 rho C_d A of its frontal area
  double contactStiffness_N_m = 0.0;   // K of its base on the bed (k x footprint, or the per-node K_F)
  double contactDamping_Ns_m = 0.0;    // c of its base against motion into the bed; the bed's
                                       // shear spring holding the base has the same K and c
  double friction = 0.0;               // mu of its base
};

struct Model {
  explicit Model(const ModelDef& def);

  ModelDef def;  // as given (after defaults), for reports
  Ocean ocean;
  BuoyModel buoy;
  double seabedFriction = 0.0;              // mu; 0 = no friction
  double seabedFrictionVelocity_m_s = 0.01; // v_c of the regularised friction
  Vec3 anchor_m = Vec3::Zero();             // (0, 0, h)
  TopMotion top;                            // prescribed (a fairlead) or none (the free buoy)
  bool hasSinker = false;                   // node n is a sinker (a free node), not a fixed anchor
  SinkerModel sinker;                       // hasSinker only
  // A spar buoy (buoy.model: spar): a rigid body whose padeye is node 0. Its attitude is the
  // state's head block (spar_pose.hpp), before the line's nodes; the point buoy's fields and
  // node 0's buoy mass are then unused.
  bool hasSpar = false;
  SparModel spar;                           // hasSpar only
  Wind wind;

  // Node 0 follows top (no buoy, no dynamic unknowns of its own: its state rows are inert).
  bool prescribedTop() const { return top.prescribed(); }
  int firstFreeNode() const { return prescribedTop() ? 1 : 0; }

  int elementCount() const { return static_cast<int>(restLength_m.size()); }
  int freeNodeCount() const { return elementCount() + (hasSinker ? 1 : 0); }
  // StateLayout::kPerNode per free node, after a spar's head block.
  int stateSize() const { return 6 * freeNodeCount() + lineStateOffset(); }
  int lineStateOffset() const { return hasSpar ? 6 : 0; }  // where node 0's block starts in y
  int sinkerNode() const { return elementCount(); }      // hasSinker only

  // Per element, e = 0..n-1.
  std::vector<double> restLength_m;      // L0
  std::vector<double> arcStart_m;        // unstretched arc length of node e from the buoy
  std::vector<int> segmentIndex;         // into def.line.segments
  std::vector<TensionLaw> law;
  std::vector<double> diameter_m;
  std::vector<double> breakingStrength_N;  // B_s (Synthetic)
  std::vector<double> axialStiffness_N;    // EA (Linear)
  std::vector<double> damping_Ns;          // C_D
  std::vector<DampingActs> dampingActs;    // while taut (eq. 14) or always (MoorDyn)
  std::vector<DragModel> dragModel;
  std::vector<double> dragFactor_kg_m2;    // 1/2 rho C_n d: drag per unit length / |V|^2 (Morison: / |V_n|^2)
  std::vector<double> axialDragFactor_kg_m2;  // Morison: 1/2 rho C_dt pi d; 0 otherwise
  // Morison: (C_at - C_an) rho (pi d^2 / 4) L0, the added mass along the element beyond the
  // normal one (which is in nodeMass_kg); half to each node along its unit vector. 0 otherwise.
  std::vector<double> axialAddedMassExcess_kg;
  std::vector<double> netWeight_N;         // (W - B) of the element, +Z down (eq. 22-24)

  // Per node, i = 0..n (the anchor's entries are unused by the dynamics).
  std::vector<double> nodeMass_kg;         // M_i incl. added mass, clump and (node 0) buoy
  std::vector<double> inverseNodeMass_1_kg;  // 1 / M_i (every right-hand side divides by it)
  std::vector<double> clumpNetWeight_N;    // (1 - 1/sigma) m g, +Z down; 0 without clump
  std::vector<double> clumpDragFactor_kg_m;  // 1/2 rho C_d A; 0 without clump
  std::vector<double> nodeArc_m;           // unstretched arc length from the buoy
  // The seabed under each line node (eq. 29): its spring K_i (the per-node K_F, or k d_i l_i
  // on the node's contact area) and damping c_i against motion into the bed. Node n's are
  // unused (the anchor is fixed, or the sinker has its own).
  std::vector<double> seabedStiffness_N_m;
  std::vector<double> seabedDamping_Ns_m;
  // Whether a node's mass depends on direction (an adjacent element has axialAddedMassExcess_kg).
  std::vector<char> directionalMass;
  bool anyDirectionalMass = false;

  // The nodes that carry a clump weight, in order down the line (for drawings).
  std::vector<std::size_t> clumpNodes() const;

 private:
  void setSeabedContact();
};

}  // namespace buoysim
