#include "core/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/model/line_breakpoints.hpp"

namespace buoysim {

namespace {

std::string joinIssues(const std::vector<DefIssue>& issues) {
  std::string text = "invalid model:";
  for (const DefIssue& issue : issues) text += "\n  " + issue.keyPath + ": " + issue.message;
  return text;
}

// Elements per piece between breakpoints: at least one each, the rest in proportion to
// length (largest remainder), so elements are as even as the breakpoints allow.
std::vector<int> elementsPerPiece(const std::vector<double>& pieceLengths_m, int elements) {
  const double total_m = std::accumulate(pieceLengths_m.begin(), pieceLengths_m.end(), 0.0);
  const int pieces = static_cast<int>(pieceLengths_m.size());
  std::vector<int> counts(pieces, 1);
  std::vector<double> remainders(pieces, 0.0);
  int assigned = pieces;
  for (int p = 0; p < pieces; ++p) {
    const double share = elements * pieceLengths_m[p] / total_m;
    const int extra = std::max(0, static_cast<int>(std::floor(share)) - 1);
    counts[p] += extra;
    assigned += extra;
    remainders[p] = share - counts[p];
  }
  while (assigned > elements) {  // pieces shorter than one element each took one
    int worst = -1;
    for (int p = 0; p < pieces; ++p)
      if (counts[p] > 1 && (worst < 0 || remainders[p] < remainders[worst])) worst = p;
    --counts[worst];
    remainders[worst] += 1.0;
    --assigned;
  }
  while (assigned < elements) {
    const auto best = std::max_element(remainders.begin(), remainders.end()) - remainders.begin();
    ++counts[best];
    remainders[best] -= 1.0;
    ++assigned;
  }
  return counts;
}

int segmentAt(const LineDef& line, double arc_m) {
  double end_m = 0.0;
  for (int s = 0; s < static_cast<int>(line.segments.size()); ++s) {
    end_m += line.segments[s].length_m;
    if (arc_m < end_m) return s;
  }
  return static_cast<int>(line.segments.size()) - 1;
}

}  // namespace

ModelError::ModelError(std::vector<DefIssue> issues)
    : std::runtime_error(joinIssues(issues)), issues_(std::move(issues)) {}

Model::Model(const ModelDef& modelDef) : def(modelDef) {
  if (std::vector<DefIssue> issues = validateModelDef(def); !issues.empty()) throw ModelError(std::move(issues));

  ocean = Ocean(def.water, def.waves, def.current);
  wind = Wind(def.wind);
  hasSpar = def.top.type == TopType::Buoy && def.buoy.model == BuoyModelType::Spar;
  if (hasSpar) spar = makeSparModel(def.buoy, def.water.density_kg_m3);
  const double rho = def.water.density_kg_m3;
  const double g = def.water.gravity_m_s2;

  buoy.mass_kg = def.buoy.mass_kg;
  buoy.addedMass_kg = def.buoy.added_mass_kg;
  buoy.diameter_m = def.buoy.diameter_m;
  buoy.height_m = def.buoy.height_m;
  buoy.mastHeight_m = def.buoy.mast_height_m;
  buoy.waterplaneArea_m2 = std::numbers::pi * def.buoy.diameter_m * def.buoy.diameter_m / 4.0;
  buoy.buoyancyCoeff_N_m = rho * g * buoy.waterplaneArea_m2;  // eq. 25
  buoy.dragX = def.buoy.drag_x;
  buoy.dragZ = def.buoy.drag_z;
  seabedFriction = def.seabed.friction;
  seabedFrictionVelocity_m_s = def.seabed.friction_velocity_m_s;
  anchor_m = {0.0, 0.0, def.water.depth_m};
  top = TopMotion(def.top, ocean);

  // Discretise: nodes on every breakpoint, elements even within each piece.
  const std::vector<double> breaks_m = lineBreakpoints_m(def.line);
  std::vector<double> pieceLengths_m;
  for (size_t p = 0; p + 1 < breaks_m.size(); ++p) pieceLengths_m.push_back(breaks_m[p + 1] - breaks_m[p]);
  const std::vector<int> counts = elementsPerPiece(pieceLengths_m, def.line.elements);

  std::vector<double> elementMass_kg;
  std::vector<double> elementAddedMass_kg;
  for (size_t p = 0; p < pieceLengths_m.size(); ++p) {
    const double length_m = pieceLengths_m[p] / counts[p];
    for (int j = 0; j < counts[p]; ++j) {
      const double start_m = breaks_m[p] + j * length_m;
      const int s = segmentAt(def.line, start_m + 0.5 * length_m);
      const SegmentDef& segment = def.line.segments[s];
      const double mass_kg = segment.mass_per_length_kg_m * length_m;
      const double area_m2 = std::numbers::pi * segment.diameter_m * segment.diameter_m / 4.0;
      restLength_m.push_back(length_m);
      arcStart_m.push_back(start_m);
      segmentIndex.push_back(s);
      law.push_back(segment.law);
      diameter_m.push_back(segment.diameter_m);
      breakingStrength_N.push_back(segment.breaking_strength_N);
      axialStiffness_N.push_back(segment.axial_stiffness_N);
      damping_Ns.push_back(segment.damping_Ns);
      dampingActs.push_back(segment.damping_acts);
      const bool morison = segment.drag_model == DragModel::Morison;
      dragModel.push_back(segment.drag_model);
      dragFactor_kg_m2.push_back(0.5 * rho * segment.drag_normal * segment.diameter_m);  // eq. 15-18
      axialDragFactor_kg_m2.push_back(
          morison ? 0.5 * rho * segment.drag_axial * std::numbers::pi * segment.diameter_m : 0.0);
      const double displaced_kg = rho * area_m2 * length_m;
      axialAddedMassExcess_kg.push_back(
          morison ? (segment.added_mass_axial - segment.added_mass_normal) * displaced_kg : 0.0);
      netWeight_N.push_back((1.0 - 1.0 / segment.specific_gravity) * mass_kg * g);       // eq. 22-24
      elementMass_kg.push_back(mass_kg);
      elementAddedMass_kg.push_back((morison ? segment.added_mass_normal : segment.added_mass) * displaced_kg);
    }
  }

  const int n = elementCount();
  nodeMass_kg.assign(n + 1, 0.0);
  clumpNetWeight_N.assign(n + 1, 0.0);
  clumpDragFactor_kg_m.assign(n + 1, 0.0);
  nodeArc_m.assign(n + 1, 0.0);
  directionalMass.assign(n + 1, 0);
  for (int e = 0; e < n; ++e) {
    if (axialAddedMassExcess_kg[e] != 0.0) directionalMass[e] = directionalMass[e + 1] = 1;
    const double half_kg = 0.5 * (elementMass_kg[e] + elementAddedMass_kg[e]);  // eq. 1-2: M_i
    nodeMass_kg[e] += half_kg;
    nodeMass_kg[e + 1] += half_kg;
    nodeArc_m[e + 1] = arcStart_m[e] + restLength_m[e];
  }
  anyDirectionalMass = std::find(directionalMass.begin(), directionalMass.end(), 1) != directionalMass.end();
  if (!prescribedTop() && !hasSpar) nodeMass_kg[0] += buoy.mass_kg + buoy.addedMass_kg;
  for (const ClumpDef& clump : def.line.clumps) {
    const auto nearest = std::min_element(nodeArc_m.begin(), nodeArc_m.end(), [&](double a, double b) {
      return std::abs(a - clump.at_m) < std::abs(b - clump.at_m);
    });
    const auto node = nearest - nodeArc_m.begin();
    nodeMass_kg[node] += clump.mass_kg;
    clumpNetWeight_N[node] += (1.0 - 1.0 / clump.specific_gravity) * clump.mass_kg * g;
    clumpDragFactor_kg_m[node] += 0.5 * rho * clump.drag * clump.area_m2;
  }
  if (def.anchor.type == AnchorType::Sinker) {
    hasSinker = true;
    const AnchorDef& block = def.anchor;
    sinker.mass_kg = block.mass_kg;
    sinker.netWeight_N = (1.0 - 1.0 / block.specific_gravity) * block.mass_kg * g;
    sinker.dragFactor_kg_m = 0.5 * rho * block.drag * block.area_m2;
    sinker.friction = block.friction;
    nodeMass_kg[n] += block.mass_kg;
    clumpDragFactor_kg_m[n] += sinker.dragFactor_kg_m;  // drag like a clump's (drag.hpp)
  }
  setSeabedContact();
  inverseNodeMass_1_kg.resize(nodeMass_kg.size());
  for (std::size_t i = 0; i < nodeMass_kg.size(); ++i) inverseNodeMass_1_kg[i] = 1.0 / nodeMass_kg[i];
}

// Each node's share of the bed: per node, the paper's K_F; per unit area, k on the contact
// area 1/2 (d_{e-1} L_{e-1} + d_e L_e) of the node's half elements (MoorDyn's kBot on d l).
// A damping ratio zeta gives c = 2 zeta sqrt(K M) with the node's mass M (added mass included).
void Model::setSeabedContact() {
  const SeabedDef& bed = def.seabed;
  const bool perArea = bed.stiffness_Pa_m != 0.0;
  const int n = elementCount();
  const auto dampingOf = [&](double stiffness_N_m, double area_m2, double mass_kg) {
    if (bed.damping_ratio != 0.0) return 2.0 * bed.damping_ratio * std::sqrt(stiffness_N_m * mass_kg);
    return bed.damping_Pa_s_m * area_m2;
  };
  seabedStiffness_N_m.assign(n + 1, 0.0);
  seabedDamping_Ns_m.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    double area_m2 = 0.5 * diameter_m[i] * restLength_m[i];
    if (i > 0) area_m2 += 0.5 * diameter_m[i - 1] * restLength_m[i - 1];
    seabedStiffness_N_m[i] = perArea ? bed.stiffness_Pa_m * area_m2 : bed.stiffness_N_m;
    seabedDamping_Ns_m[i] = dampingOf(seabedStiffness_N_m[i], area_m2, nodeMass_kg[i]);
  }
  if (!hasSinker) return;
  const double footprint_m2 = def.anchor.footprint_m2;
  sinker.contactStiffness_N_m = perArea ? bed.stiffness_Pa_m * footprint_m2 : bed.stiffness_N_m;
  sinker.contactDamping_Ns_m = dampingOf(sinker.contactStiffness_N_m, footprint_m2, nodeMass_kg[n]);
}

std::vector<std::size_t> Model::clumpNodes() const {
  std::vector<std::size_t> nodes;
  for (std::size_t i = 0; i < clumpNetWeight_N.size(); ++i)
    if ((clumpNetWeight_N[i] != 0.0 || clumpDragFactor_kg_m[i] != 0.0) && !(hasSinker && int(i) == sinkerNode()))
      nodes.push_back(i);
  return nodes;
}

}  // namespace buoysim
