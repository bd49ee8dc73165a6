// Whitecaps against their definition: foam where the surface's Jacobian falls below the
// onset, none above it; it fades as e^{-t / kFade_s} once the sea stops breaking there and is
// renewed where it breaks again; a memory with no past replays the seconds before; a steep
// regular wave breaks at its crests and the paper's 1 m swell nowhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/surface_patch.hpp"
#include "render/whitecap_foam.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {


TEST(WhitecapFoam, BreaksBelowTheOnsetAndFullyAtTheFullJacobian) {
  EXPECT_EQ(WhitecapFoam::breaking(1.0f), 0.0f);
  EXPECT_EQ(WhitecapFoam::breaking(WhitecapFoam::kOnsetJacobian + 1e-4f), 0.0f);
  EXPECT_GT(WhitecapFoam::breaking(WhitecapFoam::kOnsetJacobian - 0.02f), 0.0f);
  EXPECT_EQ(WhitecapFoam::breaking(WhitecapFoam::kFullJacobian), 1.0f);
  EXPECT_EQ(WhitecapFoam::breaking(0.2f), 1.0f);
}

// Foam made at t0 and no breaking since: e^{-(t - t0) / kFade_s} of it left at t; where the
// sea breaks again, renewed.
TEST(WhitecapFoam, FadesOverSecondsAndIsRenewedWhereTheSeaBreaksAgain) {
  const std::vector<float> breakingSea(4, 0.7f), calmSea(4, 1.0f);
  WhitecapFoam foam;
  const auto sea = [&](double breaksUntil_s) {
    return [&, breaksUntil_s](double t_s) -> const std::vector<float>& { return t_s <= breaksUntil_s ? breakingSea : calmSea; };
  };
  foam.advance(10.0, 4, sea(10.0));
  ASSERT_FLOAT_EQ(foam.cover()[0], 1.0f);
  double t_s = 10.0;
  for (int frame = 1; frame <= 90; ++frame) foam.advance(t_s = 10.0 + frame / 30.0, 4, sea(10.0));
  EXPECT_NEAR(foam.cover()[2], std::exp(-3.0 / WhitecapFoam::kFade_s), 1e-4);
  foam.advance(t_s + 1.0 / 30.0, 4, sea(100.0));
  EXPECT_FLOAT_EQ(foam.cover()[2], 1.0f);
}

// Without a past (a first frame, a step back, a jump) the memory replays kMemory_s before t:
// the same cover, within its coarser steps, as frame after frame at 30 frames/s.
TEST(WhitecapFoam, AMemoryWithNoPastReplaysTheSecondsBefore) {
  const std::vector<float> breakingSea(2, 0.7f), calmSea(2, 1.0f);
  const auto sea = [&](double t_s) -> const std::vector<float>& { return t_s <= 20.4 ? breakingSea : calmSea; };
  WhitecapFoam framed, replayed, jumped;
  for (int frame = 0; frame <= 120; ++frame) framed.advance(19.0 + frame / 30.0, 2, sea);
  replayed.advance(23.0, 2, sea);
  jumped.advance(3.0, 2, sea);
  jumped.advance(23.0, 2, sea);  // 20 s later: beyond the memory
  const double expected = std::exp(-(23.0 - 20.4) / WhitecapFoam::kFade_s);
  EXPECT_NEAR(framed.cover()[0], expected, 0.02);
  EXPECT_NEAR(replayed.cover()[0], expected, WhitecapFoam::kStep_s / WhitecapFoam::kFade_s * expected);
  EXPECT_FLOAT_EQ(jumped.cover()[0], replayed.cover()[0]);
  // Back in time: the memory starts again.
  framed.advance(21.0, 2, sea);
  WhitecapFoam fresh;
  fresh.advance(21.0, 2, sea);
  EXPECT_FLOAT_EQ(framed.cover()[1], fresh.cover()[1]);
}

// A regular wave of steepness k a = 0.22 (J = 1 - k a coth(kh) cos psi) breaks at its
// crests: the patch's foam is thick there and thin half a wave behind; the paper's 1 m swell
// (k a = 0.02) never breaks.
TEST(WhitecapFoam, ASteepWaveBreaksAtItsCrestsAndThePapersSwellNowhere) {
  ModelDef def = test::paperModelDef();
  def.waves.height_m = 4.0;
  def.waves.period_s = 6.0;
  const Model steep(def);
  const SurfaceField field = oceanSurface(steep.ocean);
  SurfacePatch patch(field, systemBounds(steep, test::syntheticFrame(steep, 0.0), field.amplitude_m));
  const double t_s = 60.0, k = steep.ocean.waveNumber_rad_m(), omega = steep.ocean.angularFrequency_rad_s();
  patch.advance(t_s);
  const int n = patch.size();
  const auto& foam = patch.foamLevels().front();
  // Along a row of texels (the wave runs along X), the cover at the texels nearest a crest
  // and a trough (the drawn crest leans a little: the labels of their particles).
  double crestCover = 0.0, troughCover = 1.0;
  for (int i = n / 4; i < 3 * n / 4; ++i) {
    const double x_m = patch.origin_m().x() + patch.spacing_m() * i;
    const double phase = std::remainder(k * x_m - omega * t_s, 2.0 * std::numbers::pi);
    const double cover = foam[static_cast<std::size_t>(n / 2 * n + i)] / 255.0;
    if (std::abs(phase) < 0.3) crestCover = std::max(crestCover, cover);
    if (std::abs(std::abs(phase) - std::numbers::pi) < 0.3) troughCover = std::min(troughCover, cover);
  }
  EXPECT_GT(crestCover, 0.7);
  EXPECT_LT(troughCover, 0.4);
  const Model paper(test::paperModelDef());
  const SurfaceField swell = oceanSurface(paper.ocean);
  SurfacePatch gentle(swell, systemBounds(paper, test::syntheticFrame(paper, 0.0), swell.amplitude_m));
  gentle.advance(t_s);
  for (const auto& level : gentle.foamLevels())
    EXPECT_TRUE(std::all_of(level.begin(), level.end(), [](std::uint8_t cover) { return cover == 0; }));
}

}  // namespace
}  // namespace buoysim
