#include "core/statics/statics_shooting.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/body/spar_attitude.hpp"
#include "core/line/buoy_forces.hpp"
#include "core/line/drag.hpp"
#include "core/line/tension_law.hpp"

namespace buoysim {

namespace {

// What the buoy itself puts on node 0 at rest there: the point buoy's load (eq. 25-28), or a
// spar's at the attitude it takes for that padeye (spar_attitude.hpp).
Vec3 topLoad_N(const Model& model, const Ocean& calm, const Vec3& position_m, const Vec3& water_m_s) {
  if (model.hasSpar) return balanceSparAttitude(model.spar, calm, model.wind, position_m).load.load.head<3>();
  return buoyLoad(model, calm, 0.0, position_m, Vec3::Zero(), water_m_s).force_N;
}

// A line node's net weight (eq. 22-24): half of each element beside it and its clump.
double nodeNetWeight_N(const Model& model, int node) {
  double weight_N = model.clumpNetWeight_N[node] + 0.5 * model.netWeight_N[node];
  if (node > 0) weight_N += 0.5 * model.netWeight_N[node - 1];
  return weight_N;
}

// Where node i rests on the bed: pressed in until the bed's spring carries the node's net
// weight (seabed_contact.hpp), at Z = h on a bed without stiffness.
double bedLevel_m(const Model& model, int node) {
  const double depth_m = model.anchor_m.z();
  const double stiffness_N_m = model.seabedStiffness_N_m[node];
  if (!(stiffness_N_m > 0.0)) return depth_m;
  return depth_m + std::max(nodeNetWeight_N(model, node), 0.0) / stiffness_N_m;
}

// Whether march lays the line on the bed. FreeHanging ignores the bed, with the loading
// functions' drag (eqs. 15-18) whatever a segment's drag model, as the free shot always had
// it: for a Morison line it is a start that the iteration corrects. OnBed takes each segment's
// own drag and lays every element from the lowest node of the hanging part on (the first whose
// element below would rise) straight along the bed, in the direction of the horizontal
// tension, the bed carrying the vertical loads; the end's Z it returns is h plus how far below
// its bed level that node came before it was laid there: the shot's miss in Z.
enum class Bed { FreeHanging, OnBed };

// Marches from the buoy at top_m to the end of the line; positions receives the nodes.
// Node e's balance: F_e = F_{e-1} - (external force on node e), F_e = T_e t_e of element e.
// The current may change with depth: an element's drag takes the mean of the water velocity
// at its two ends, the lower one found with the element's direction.
Vec3 march(const Model& model, const Ocean& calm, const Vec3& top_m, std::vector<Vec3>& positions,
           Bed bed = Bed::FreeHanging) {
  const int n = model.elementCount();
  const CurrentProfile& current = calm.current();
  const bool uniform = current.type() == CurrentProfileType::Uniform;
  const Vec3 nan = Vec3::Constant(NAN);
  Vec3 position = top_m;
  Vec3 water_m_s = current.velocity_m_s(position.z());
  Vec3 tensionAbove = Vec3::Zero();  // F_{e-1}
  Vec3 halfDragAbove = Vec3::Zero();
  positions.resize(n);
  int touchdown = -1;  // the first node on the bed (Bed::OnBed)
  double touchdownHeight_m = 0.0;  // its height above its bed level before it was laid there
  for (int e = 0; e < n; ++e) {
    if (bed == Bed::OnBed && touchdown < 0 && e > 0 && tensionAbove.z() - nodeNetWeight_N(model, e) <= 0.0) {
      // Node e's weight takes up what is left of the tension's downward part: the element
      // below it would rise (the hanging part's lowest point), so the line beyond lies on the bed.
      touchdown = e;
      touchdownHeight_m = bedLevel_m(model, e) - position.z();
      tensionAbove.z() = 0.0;
      halfDragAbove.z() = 0.0;
    }
    if (touchdown >= 0) {
      position.z() = bedLevel_m(model, e);
      water_m_s = current.velocity_m_s(position.z());
    }
    positions[e] = position;
    Vec3 known = halfDragAbove;
    // Summed left to right from the drag above, in the 2-D model's order.
    known.z() = known.z() + model.clumpNetWeight_N[e] + 0.5 * model.netWeight_N[e];
    if (e > 0) known.z() += 0.5 * model.netWeight_N[e - 1];
    known += (model.clumpDragFactor_kg_m[e] * water_m_s) * horizontalLength(water_m_s);
    if (e == 0) known += topLoad_N(model, calm, position, water_m_s);
    const ElementLaw law = elementLaw(model, e);
    Vec3 halfDrag = Vec3::Zero();
    Vec3 force, direction, lowerWater_m_s = water_m_s;
    double length_m = model.restLength_m[e];
    // The element's drag depends on its direction (and, in a sheared current, on the depth of
    // its lower end): a fixed point, 8 rounds in a uniform current, to convergence otherwise.
    if (touchdown >= 0) known.z() = 0.0;  // the bed carries it
    for (int iteration = 0; iteration < (uniform ? 8 : 60); ++iteration) {
      const Vec3 previousDrag = halfDrag;
      force = tensionAbove - known - halfDrag;
      if (touchdown >= 0) force.z() = 0.0;
      // hypot(hypot(x, 0), z) = hypot(x, z): in a vertical plane along +X the 2-D arithmetic.
      const double tension_N = std::hypot(std::hypot(force.x(), force.y()), force.z());
      if (!(tension_N > 0.0)) return nan;
      direction = force / tension_N;
      length_m = model.restLength_m[e] * (1.0 + firstLoadingStrain(law, tension_N));
      if (!uniform)
        lowerWater_m_s = current.velocity_m_s(position.z() + length_m * direction.z());
      const Vec3 meanWater_m_s = 0.5 * (water_m_s + lowerWater_m_s);
      const Vec3 drag = bed == Bed::OnBed ? lineElementDrag_N(model, e, length_m, direction, meanWater_m_s)
                                          : elementDrag_N(model.dragFactor_kg_m2[e], length_m, direction, meanWater_m_s);
      halfDrag = 0.5 * drag;
      if (!uniform && iteration >= 8 && (halfDrag - previousDrag).norm() <= 1e-15 * (1.0 + tension_N)) break;
    }
    // A chain folding back on the bed, at the touchdown or beyond (shootGroundedLine).
    if (touchdown >= 0 && force.dot(tensionAbove) <= 0.0) return nan;
    position += length_m * direction;
    water_m_s = lowerWater_m_s;
    tensionAbove = force;
    halfDragAbove = halfDrag;
  }
  // Without a lowest point above the end the line hangs free to it, and the end's own miss
  // goes on continuously from the lowest point's when that point reaches the end.
  if (touchdown >= 0) position.z() = model.anchor_m.z() - touchdownHeight_m;
  return position;
}

}  // namespace

namespace {

// Newton's method on the buoy's K coordinates (K = 2 in a plane, 3 in 3-D): fixed-size
// Eigen types, so that the planar solve is the 2-D model's to the last bit.
template <int K>
std::optional<Eigen::VectorXd> shootWith(const Model& model, const StaticCoordinates& coordinates,
                                         const Eigen::VectorXd& guessTop, Bed bed) {
  using Vector = Eigen::Matrix<double, K, 1>;
  using Matrix = Eigen::Matrix<double, K, K>;
  const Ocean calm = model.ocean.withoutWaves();
  const int n = model.elementCount();
  const double tolerance_m = 1e-10 * (1.0 + model.anchor_m.z());
  std::vector<Vec3> positions;
  Vector top = guessTop.head<K>();
  auto miss = [&](const Vector& p) {
    std::array<double, 3> buffer{};  // coordinates.perNode() <= 3 entries
    std::copy(p.data(), p.data() + K, buffer.data());
    const Vec3 end = march(model, calm, coordinates.position(buffer.data()), positions, bed);
    coordinates.project(end - model.anchor_m, buffer.data());
    return Vector(Eigen::Map<const Vector>(buffer.data()));
  };
  auto lineOf = [&](const Vector& p) {
    miss(p);  // positions hold the line of this top
    Eigen::VectorXd q(K * n);
    for (int i = 0; i < n; ++i) coordinates.project(positions[i], q.data() + K * i);
    return q;
  };
  // In a sheared current the end point is smooth only to about 1e-6 m (the drag's fixed
  // point, the power law's infinite slope at the seabed): a shot that stalls that close is
  // still the best start the iteration on node positions can have.
  const double closeEnough_m = 1e-4 * (1.0 + model.anchor_m.z());
  Vector residual = miss(top);
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (!residual.allFinite()) return std::nullopt;
    if (residual.norm() < tolerance_m) return lineOf(top);
    Matrix jacobian;
    for (int c = 0; c < K; ++c) {
      Vector perturbed = top;
      perturbed[c] += 1e-7 * (1.0 + std::abs(top[c]));
      jacobian.col(c) = (miss(perturbed) - residual) / (perturbed[c] - top[c]);
    }
    const Vector step = -jacobian.fullPivLu().solve(residual);
    if (!step.allFinite()) return std::nullopt;
    bool improved = false;
    for (double fraction = 1.0; fraction > 1e-3 && !improved; fraction *= 0.5) {
      const Vector trial = top + fraction * step;
      const Vector trialResidual = miss(trial);
      if (trialResidual.allFinite() && trialResidual.norm() < residual.norm()) {
        top = trial;
        residual = trialResidual;
        improved = true;
      }
    }
    if (!improved) break;
  }
  if (residual.allFinite() && residual.norm() < closeEnough_m) return lineOf(top);
  return std::nullopt;
}

}  // namespace

std::optional<Eigen::VectorXd> shootStaticLine(const Model& model, const StaticCoordinates& coordinates,
                                               const Eigen::VectorXd& guessTop) {
  return coordinates.planar ? shootWith<2>(model, coordinates, guessTop, Bed::FreeHanging)
                            : shootWith<3>(model, coordinates, guessTop, Bed::FreeHanging);
}

std::optional<Eigen::VectorXd> shootGroundedLine(const Model& model, const StaticCoordinates& coordinates,
                                                 const Eigen::VectorXd& guessTop) {
  return coordinates.planar ? shootWith<2>(model, coordinates, guessTop, Bed::OnBed)
                            : shootWith<3>(model, coordinates, guessTop, Bed::OnBed);
}

std::optional<Eigen::VectorXd> stillWaterStaticLine(const Model& model, const StaticCoordinates& coordinates) {
  const Ocean calm = model.ocean.withoutWaves();
  const int n = model.elementCount();
  std::vector<Vec3> line;
  auto endMiss_m = [&](double topZ_m) { return march(model, calm, {0.0, 0.0, topZ_m}, line).z() - model.anchor_m.z(); };
  // From awash to the buoy under water: a point buoy's cylinder, or a spar's hull below its padeye.
  double shallow_m = 0.0, deep_m = model.hasSpar ? model.spar.length_m - model.spar.padeye_m : model.buoy.height_m;
  if (model.hasSpar) shallow_m = -model.spar.padeye_m;
  const double shallowMiss = endMiss_m(shallow_m), deepMiss = endMiss_m(deep_m);
  if (!std::isfinite(shallowMiss) || !std::isfinite(deepMiss) || (shallowMiss > 0.0) == (deepMiss > 0.0))
    return std::nullopt;
  for (int iteration = 0; iteration < 80; ++iteration) {
    const double middle_m = 0.5 * (shallow_m + deep_m);
    const double miss = endMiss_m(middle_m);
    if (!std::isfinite(miss)) return std::nullopt;
    ((miss > 0.0) == (shallowMiss > 0.0) ? shallow_m : deep_m) = middle_m;
  }
  // Of the two sides of the step, take the one whose end lies below the anchor: lifting the
  // rest of the line onto the anchor then shortens (slackens) the element that turns over.
  const double top_m = endMiss_m(shallow_m) > 0.0 ? shallow_m : deep_m;
  const double miss_m = endMiss_m(top_m);
  // The fold's tip: the last element that points down right after one that points up.
  int tip = -1;
  for (int e = 1; e < n; ++e) {
    const double zNext = e + 1 < n ? line[e + 1].z() : model.anchor_m.z() + miss_m;
    const bool up = line[e].z() < line[e - 1].z();
    if (up && zNext > line[e].z()) tip = e;
  }
  if (tip < 0 || miss_m > model.restLength_m[tip]) return std::nullopt;
  for (int i = tip + 1; i < n; ++i) line[i].z() -= miss_m;
  const int k = coordinates.perNode();
  Eigen::VectorXd q(k * n);
  for (int i = 0; i < n; ++i) coordinates.project(line[i], q.data() + k * i);
  return q;
}

}  // namespace buoysim
