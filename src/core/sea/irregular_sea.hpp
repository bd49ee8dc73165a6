// The kinematics of an irregular sea: a sum of linear Airy components (MODEL.md "Irregular
// seas"), with the start-up ramp and the rule above the mean level (Wheeler or clamp).
// Frame as Ocean's: X, Y horizontal, Z positive DOWN; eta positive up.
//
// Speed: the dynamics evaluates the velocity at every node on every right-hand side, so
// waterVelocities_m_s() shares work. Per component it precomputes a_j omega_j / (1 - e^{-2kh}),
// k_j cos theta_j, k_j sin theta_j; per time, cos and sin of phi_j - omega_j t once for all
// nodes; per node, cos/sin of the horizontal phase and the depth factors e^{-kZ'},
// e^{-2k(h - Z')} at the nearest point of a grid (spacing 0.1 / k_max) kept in SeaCache,
// moved to the node by the angle-addition and exponential series of the small offset
// (|k offset| <= 0.071, series to 9th order: exact to round-off), in the kernel of
// sea_kernel.hpp (lanes of partial sums in a fixed order: vectorised, and the same bits on
// every instruction set). The result is a function of (position, t) alone: the cache only
// saves work.
#pragma once

#include <span>
#include <vector>

#include "core/model/model_def.hpp"
#include "core/sea/sea_kernel.hpp"
#include "core/sea/sea_knots.hpp"
#include "core/vec3.hpp"
#include "core/sea/wave_components.hpp"

namespace buoysim {

// Per-run scratch of IrregularSea::waterVelocities_m_s (one per Dynamics; not shared by threads).
struct SeaCache {
  double time_s = 0.0;
  bool timeValid = false;
  std::vector<double> timeCos, timeSin;  // cos, sin of phi_j - omega_j t
  struct NodeAnchor {
    long long ix = 0, iy = 0, iz = 0;
    bool horizontalValid = false, depthValid = false;
  };
  std::vector<NodeAnchor> anchors;
  // Per node, stride = component count: cos, sin of k_j . X0 and e^{-k Z0}, e^{-2k(h - Z0)}.
  std::vector<double> cos0, sin0, decay0, reflect0;
  std::vector<double> cosPsi, sinPsi;  // one node's, between the kernel's two passes
  std::vector<double> phase;           // angles on their way to sinCosMany
  SeaKnotCache knots;                  // the interpolated kinematics' knots (sea_knots.hpp)
};

struct SeaAxisScratch;

class IrregularSea {
 public:
  // interpolate: waterVelocities_m_s from knots (sea_knots.hpp), not the exact sums.
  IrregularSea(std::vector<WaveComponent> components, double depth_m, double ramp_s, WaveKinematics rule,
               bool interpolate = false);

  const std::vector<WaveComponent>& components() const { return components_; }
  WaveKinematics kinematics() const { return rule_; }
  double significantHeight_m() const;  // 4 sqrt(m0)
  double peakPeriod_s() const;         // of the largest component
  double peakWavenumber_rad_m() const;

  double rampFactor(double t_s) const;
  double elevation_m(double x_m, double y_m, double t_s) const;
  // Wave velocity (no current) at a point, each component summed straight from its formula.
  Vec3 velocity_m_s(const Vec3& position_m, double t_s) const;
  Vec3 displacement_m(const Vec3& position_m, double t_s) const;
  // The waves' acceleration (no current) and dynamic pressure over the density (m^2/s^2) at a
  // point, each component summed from its formula (what a rigid body's strips and faces feel).
  struct Motion {
    Vec3 velocity_m_s = Vec3::Zero();
    Vec3 acceleration_m_s2 = Vec3::Zero();
    double pressure_m2_s2 = 0.0;
  };
  Motion motion(const Vec3& position_m, double t_s) const;
  // motion() at the axis points p_i = origin + s_i axis for the heights s_i (out[i]), at once: a
  // rigid body's strips and faces. Along the axis the phase k . p and the depth factors
  // e^{-k Z'}, e^{-2k(h - Z')} change by the same factors from point to point for equal
  // spacings, so each component costs a few sines and exponentials (vectorised, vector_trig.hpp)
  // at the first point and wherever the spacing changes, and a few products per point (the
  // sums in sea_kernel.hpp's fixed lanes). The kinematic depth Z' of every point is stretched
  // with one elevation, eta_ref (the surface where the axis pierces it; Wheeler), or not at all
  // (clamp rule), and clamped to [0, h] as kinematicDepth_m does: motion() of a point stretches
  // with the elevation above the point itself, which differs by the surface's slope times the
  // horizontal offset (k a x tilt x depth: a few mm for a spar); the clamp rule's is the same.
  // Spacings within 1e-12 of each other count as equal (a cylinder's equal strips, whose heights
  // round differently). heights_m and out have one size; `scratch` is the caller's (no
  // allocation once it has grown).
  void axisMotions(const Vec3& origin_m, const Vec3& axis, std::span<const double> heights_m, double t_s,
                   double etaRef_m, std::span<Motion> out, SeaAxisScratch& scratch) const;
  // The depth the kinematics are evaluated at: Wheeler h (Z + eta) / (h + eta), or Z; in [0, h].
  double kinematicDepth_m(double z_m, double elevation_m) const;

  // The same velocities as velocity_m_s at many points at one time, with shared work (or
  // interpolated, for a sea built to interpolate).
  bool interpolates() const { return interpolate_; }
  void waterVelocities_m_s(std::span<const Vec3> positions_m, double t_s, std::span<Vec3> velocity_m_s,
                           SeaCache& cache) const;
  // eta on the grid x_i = x0 + i dx (i < nx), y_j = y0 + j dy (j < ny) into out[j nx + i]:
  // per component, nx + ny sines and cosines, then two products per point (the renderer's mesh).
  void elevationGrid_m(double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                       std::span<double> out_m) const;

 private:
  struct ComponentAt {
    double psi;         // phase
    double horizontal;  // cosh(k(h - Z')) / sinh(kh)
    double vertical;    // sinh(k(h - Z')) / sinh(kh)
  };
  ComponentAt componentAt(size_t j, const Vec3& position_m, double depth_m, double t_s) const;
  void refreshTime(double t_s, SeaCache& cache) const;
  // cos and sin of the time phases phi_j - omega_j t (0 in the padding), through `scratch`.
  void timePhases(double t_s, std::vector<double>& scratch, std::vector<double>& cosPhase,
                  std::vector<double>& sinPhase) const;
  SeaComponentArrays componentArrays() const;  // the kernel's view of the padded arrays
  // The anchor of node p (grid step `step_m`) for the position, with its factors refreshed;
  // true when it moved.
  bool placeHorizontalAnchor(size_t p, const Vec3& position_m, double step_m, SeaCache& cache) const;
  bool placeDepthAnchor(size_t p, double depth_m, double step_m, SeaCache& cache) const;
  void prepareCache(size_t nodes, SeaCache& cache) const;
  // sea_knots.cpp: the interpolated path.
  void interpolatedVelocities_m_s(std::span<const Vec3> positions_m, double t_s, std::span<Vec3> velocity_m_s,
                                  SeaCache& cache) const;
  // Node p's knot at t_k, computed unless held; `keep` names the other knot in use.
  const SeaKnot& knotAt(size_t p, long long k, long long keep, SeaCache& cache) const;
  const SeaKnotCache::TimePhases& knotTimePhases(long long k, SeaCache& cache) const;

  std::vector<WaveComponent> components_;
  double depth_m_ = 60.0;
  double ramp_s_ = 0.0;
  WaveKinematics rule_ = WaveKinematics::Wheeler;
  // Per component (structure of arrays for the batched kernel, sea_kernel.hpp; padded to a
  // multiple of its lanes).
  std::vector<double> amplitude_m_, kx_, ky_, k_, cosDirection_, sinDirection_, velocityScale_, bottom_;
  std::vector<double> accelerationScale_, pressureScale_, phase_rad_;  // axisMotions' (SeaMotionArrays)
  std::vector<double> omega_;  // omega_j, padded
  double gridStep_m_ = 1.0;  // kGridPhase / k_max
  bool interpolate_ = false;
  double knotStep_s_ = 0.1;     // kKnotTimePhase / omega_max
  double knotGridStep_m_ = 0.1; // kKnotGridPhase / k_max
};

// Per-caller scratch of IrregularSea::axisMotions: per component (padded), the phases' and depth
// factors' values at the current point and their steps to the next; and Ocean's motions.
struct SeaAxisScratch {
  std::vector<double> angle, cosPsi, sinPsi, decay, reflect, cosStep, sinStep, decayStep, reflectStep;
  std::vector<IrregularSea::Motion> motions;  // Ocean::waterMotionsAlongAxis's
};

}  // namespace buoysim
