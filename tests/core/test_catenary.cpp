// The lumped-mass line against the analytic elastic catenary (Irvine, Cable Structures,
// 1981): scenes/linear_wire.yaml, a linear wire that carries only its own weight (no drag on
// the wire, no waves), held at the top by a buoy whose own current drag sets the horizontal
// tension. Checks the whole static model: weights, the linear law, geometry and statics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

// Elastic catenary with arc length s (unstretched) from the anchor, horizontal tension H,
// vertical tension V_a at the anchor, submerged weight w per unstretched length, stiffness EA.
struct Catenary {
  double H_N, anchorV_N, w_N_m, EA_N;
  double x_m(double s) const {
    return H_N * s / EA_N + H_N / w_N_m * (std::asinh((anchorV_N + w_N_m * s) / H_N) - std::asinh(anchorV_N / H_N));
  }
  double rise_m(double s) const {
    const double v0 = anchorV_N / H_N, v1 = (anchorV_N + w_N_m * s) / H_N;
    return (anchorV_N * s + 0.5 * w_N_m * s * s) / EA_N + H_N / w_N_m * (std::hypot(1.0, v1) - std::hypot(1.0, v0));
  }
  double tension_N(double s) const { return std::hypot(H_N, anchorV_N + w_N_m * s); }
};

// The catenary of length L through the anchor and the top point (span, rise), by Newton.
Catenary fitCatenary(double span_m, double rise_m, double length_m, double w_N_m, double EA_N, double H0_N,
                     double V0_N) {
  Catenary c{H0_N, V0_N, w_N_m, EA_N};
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d miss(c.x_m(length_m) - span_m, c.rise_m(length_m) - rise_m);
    if (miss.norm() < 1e-12) break;
    Eigen::Matrix2d jacobian;
    for (int k = 0; k < 2; ++k) {
      Catenary d = c;
      (k == 0 ? d.H_N : d.anchorV_N) += 1e-6 * c.H_N;
      jacobian.col(k) = (Eigen::Vector2d(d.x_m(length_m) - span_m, d.rise_m(length_m) - rise_m) - miss) / (1e-6 * c.H_N);
    }
    const Eigen::Vector2d step = jacobian.partialPivLu().solve(-miss);
    c.H_N += step[0];
    c.anchorV_N += step[1];
  }
  return c;
}

struct CatenaryErrors {
  double position = 0.0;  // worst node offset / line length
  double tension = 0.0;   // worst relative element tension error
};

CatenaryErrors catenaryErrors(int elements) {
  const SceneDef scene = loadScene("scenes/linear_wire.yaml", {"line.elements=" + std::to_string(elements)});
  const SegmentDef& wire = scene.model.line.segments.at(0);
  EXPECT_EQ(wire.law, TensionLaw::Linear);
  EXPECT_EQ(wire.drag_normal, 0.0) << "the test needs a wire without drag";
  EXPECT_EQ(scene.model.line.clumps.size(), 0u);
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged);
  const Frame& frame = statics.frame;

  const double depth_m = scene.model.water.depth_m;
  const double w_N_m = (1.0 - 1.0 / wire.specific_gravity) * wire.mass_per_length_kg_m * scene.model.water.gravity_m_s2;
  const double length_m = wire.length_m;
  const double topTension_N = frame.topTension_N();
  const Catenary catenary = fitCatenary(frame.nodeX_m.front(), depth_m - frame.nodeZ_m.front(), length_m, w_N_m,
                                        wire.axial_stiffness_N, 0.5 * topTension_N, 0.0);
  EXPECT_GT(catenary.anchorV_N, 0.0) << "the wire must leave the anchor upwards (no seabed contact)";

  double worstPosition_m = 0.0, worstTension = 0.0;
  for (int i = 0; i <= model.elementCount(); ++i) {
    const double s = length_m - model.nodeArc_m[i];
    worstPosition_m = std::max(worstPosition_m, std::hypot(frame.nodeX_m[i] - catenary.x_m(s),
                                                           frame.nodeZ_m[i] - (depth_m - catenary.rise_m(s))));
  }
  for (int e = 0; e < model.elementCount(); ++e) {
    const double s = length_m - (model.arcStart_m[e] + 0.5 * model.restLength_m[e]);
    worstTension = std::max(worstTension, std::abs(frame.elementTension_N[e] / catenary.tension_N(s) - 1.0));
  }
  return {worstPosition_m / length_m, worstTension};
}

TEST(Catenary, StaticLineIsTheElasticCatenary) {
  // Lumping the weight onto the nodes approximates the continuous cable to second order in
  // the element length: the scene's 40 elements meet 1e-4 in shape (tension 5e-4); 160 meet
  // 1e-4 in both, and the error falls ~16x for 4x the elements.
  const CatenaryErrors coarse = catenaryErrors(40);
  const CatenaryErrors fine = catenaryErrors(160);
  EXPECT_LT(coarse.position, 1e-4);
  EXPECT_LT(fine.position, 1e-4);
  EXPECT_LT(fine.tension, 1e-4);
  EXPECT_GT(coarse.tension / fine.tension, 10.0) << coarse.tension << " vs " << fine.tension;
}

}  // namespace
}  // namespace buoysim
