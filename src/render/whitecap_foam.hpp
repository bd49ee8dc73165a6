// Whitecaps: foam where the sea breaks, carried by the surface's water and fading over a few
// seconds.
//
// Where it breaks: the Jacobian J of the surface's horizontal displacement
// (lagrangian_surface.hpp: central differences of the sampled displacement), the surface's
// area over its mean area, falls below kOnsetJacobian. In a deep, long-crested sea J = 1 + a_z / g exactly (a_z the surface
// particle's vertical acceleration, d xi / d X = -sum k a cos psi = a_z / g since omega^2 = g k),
// so the criterion is the downward-acceleration criterion of breaking (Longuet-Higgins,
// 1963; Snyder & Kennedy, 1983: a crest breaks when its particles fall faster than a
// fraction of g) read for a directional sea in any depth. A linear sea's crests are blunter
// than real ones, the waves shorter than the surface patch resolves are left out and the
// differences across a few metres round the shorter ones' strain down, so the
// accelerations come out lower: the onset 0.88 (0.12 g) is set so that the storm scene
// (H_s 3 m, T_p 9 s: the sea a wind of ~12 m/s raises) keeps about 2 % of its surface white
// (2.0 % over its video window), as Monahan & O'Muircheartaigh's (1980) W = 3.84e-6 U^3.41
// gives for that wind (1.7 %; measured coverages scatter by a factor of two about it); the
// paper's 1 m swell (J >= 0.98) never breaks.
//
// How it fades: the foam of each water particle (each label of the grid, which moves with
// the water) decays as e^{-t / kFade_s} and is renewed wherever the sea breaks again:
// cover(t) = max(cover(t - dt) e^{-dt / kFade_s}, breaking(J(t))). The memory is advanced
// frame by frame; where it has no past (a first frame, a step back in time, a jump of more
// than kMemory_s) it replays the kMemory_s before, in steps of at most kStep_s, so a frame's
// foam depends on the frames before it only within that memory.
#pragma once

#include <functional>
#include <vector>


namespace buoysim {

class WhitecapFoam {
 public:
  // The foam a label takes at Jacobian J: 0 from kOnsetJacobian up, 1 at kFullJacobian and below.
  static float breaking(float jacobian);

  // Brings the memory to t: `jacobiansAt(t')` gives each label's Jacobian at time t' (called
  // for t itself last, after the times the memory has to replay). labels: how many.
  void advance(double t_s, std::size_t labels, const std::function<const std::vector<float>&(double)>& jacobiansAt);

  // Per label, 0 to 1.
  const std::vector<float>& cover() const { return cover_; }

  static constexpr float kOnsetJacobian = 0.88f;
  static constexpr float kFullJacobian = 0.76f;
  static constexpr double kFade_s = 2.5;
  static constexpr double kMemory_s = 3.0 * kFade_s;
  static constexpr double kStep_s = 0.25;

 private:
  void renew(double dt_s, const std::vector<float>& jacobians);

  std::vector<float> cover_;
  double time_s_ = 0.0;
  bool remembers_ = false;
};

}  // namespace buoysim
