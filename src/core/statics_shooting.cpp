#include "statics_shooting.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "buoy_forces.hpp"
#include "drag.hpp"
#include "tension_law.hpp"

namespace buoysim {

namespace {

// Marches from the buoy at top_m to the end of the line; q receives the node positions.
// Node e's balance: F_e = F_{e-1} - (external force on node e), F_e = T_e t_e of element e.
Vec2 march(const Model& model, const Ocean& calm, Vec2 top_m, Eigen::VectorXd& q) {
  const int n = model.elementCount();
  const double current_m_s = calm.currentSpeed_m_s();
  Vec2 position = top_m;
  Vec2 tensionAbove{0.0, 0.0};  // F_{e-1}
  Vec2 halfDragAbove{0.0, 0.0};
  q.resize(2 * n);
  for (int e = 0; e < n; ++e) {
    q[2 * e] = position.x;
    q[2 * e + 1] = position.z;
    Vec2 known{halfDragAbove.x, model.clumpNetWeight_N[e] + 0.5 * model.netWeight_N[e]};
    if (e > 0) known.z += 0.5 * model.netWeight_N[e - 1];
    known.x += model.clumpDragFactor_kg_m[e] * current_m_s * std::abs(current_m_s);
    if (e == 0) {
      const BuoyLoad buoy = buoyLoad(model, calm, 0.0, position, {0.0, 0.0}, {current_m_s, 0.0});
      known.x += buoy.force_N.x;
      known.z += buoy.force_N.z;
    }
    const ElementLaw law{model.law[e], model.breakingStrength_N[e], model.axialStiffness_N[e]};
    Vec2 halfDrag{0.0, 0.0};
    Vec2 force, direction;
    double length_m = model.restLength_m[e];
    for (int iteration = 0; iteration < 8; ++iteration) {  // the element's drag depends on its direction
      force = {tensionAbove.x - known.x - halfDrag.x, tensionAbove.z - known.z - halfDrag.z};
      const double tension_N = std::hypot(force.x, force.z);
      if (!(tension_N > 0.0)) return {NAN, NAN};
      direction = {force.x / tension_N, force.z / tension_N};
      length_m = model.restLength_m[e] * (1.0 + firstLoadingStrain(law, tension_N));
      const Vec2 drag = elementDrag_N(model.dragFactor_kg_m2[e], length_m, direction.x, direction.z, current_m_s, 0.0);
      halfDrag = {0.5 * drag.x, 0.5 * drag.z};
    }
    position = {position.x + length_m * direction.x, position.z + length_m * direction.z};
    tensionAbove = force;
    halfDragAbove = halfDrag;
  }
  return position;
}

}  // namespace

std::optional<Eigen::VectorXd> shootStaticLine(const Model& model, double guessX_m, double guessZ_m) {
  const Ocean calm = model.ocean.withoutWaves();
  const double tolerance_m = 1e-10 * (1.0 + model.anchor_m.z);
  Eigen::VectorXd q;
  Eigen::Vector2d top(guessX_m, guessZ_m);
  auto miss = [&](const Eigen::Vector2d& p) {
    const Vec2 end = march(model, calm, {p[0], p[1]}, q);
    return Eigen::Vector2d(end.x - model.anchor_m.x, end.z - model.anchor_m.z);
  };
  Eigen::Vector2d residual = miss(top);
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (!residual.allFinite()) return std::nullopt;
    if (residual.norm() < tolerance_m) {
      miss(top);  // q holds the positions of this top
      return q;
    }
    Eigen::Matrix2d jacobian;
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector2d perturbed = top;
      perturbed[c] += 1e-7 * (1.0 + std::abs(top[c]));
      jacobian.col(c) = (miss(perturbed) - residual) / (perturbed[c] - top[c]);
    }
    const Eigen::Vector2d step = -jacobian.fullPivLu().solve(residual);
    if (!step.allFinite()) return std::nullopt;
    bool improved = false;
    for (double fraction = 1.0; fraction > 1e-3 && !improved; fraction *= 0.5) {
      const Eigen::Vector2d trial = top + fraction * step;
      const Eigen::Vector2d trialResidual = miss(trial);
      if (trialResidual.allFinite() && trialResidual.norm() < residual.norm()) {
        top = trial;
        residual = trialResidual;
        improved = true;
      }
    }
    if (!improved) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Eigen::VectorXd> stillWaterStaticLine(const Model& model) {
  const Ocean calm = model.ocean.withoutWaves();
  const int n = model.elementCount();
  Eigen::VectorXd q;
  auto endMiss_m = [&](double topZ_m) { return march(model, calm, {0.0, topZ_m}, q).z - model.anchor_m.z; };
  double shallow_m = 0.0, deep_m = model.buoy.height_m;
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
  Eigen::VectorXd positions = q;
  // The fold's tip: the last element that points down right after one that points up.
  int tip = -1;
  for (int e = 1; e < n; ++e) {
    const double zNext = e + 1 < n ? positions[2 * (e + 1) + 1] : model.anchor_m.z + miss_m;
    const bool up = positions[2 * e + 1] < positions[2 * (e - 1) + 1];
    if (up && zNext > positions[2 * e + 1]) tip = e;
  }
  if (tip < 0 || miss_m > model.restLength_m[tip]) return std::nullopt;
  for (int i = tip + 1; i < n; ++i) positions[2 * i + 1] -= miss_m;
  return positions;
}

}  // namespace buoysim
