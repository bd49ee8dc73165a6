// The storm in the picture: crests break the mean surface's horizon (and do not with the
// relief switched off), the hull's waterline in the picture is the simulated elevation, no
// pixel along the horizon is darker than the sea below it at 2, 5 and 10 degrees, a crest
// hides the part of the hull behind it that its geometry says, and the foam ring round the
// hull grows as the hull moves through the surface.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "pixel_checks.hpp"
#include "render/frame_renderer.hpp"
#include "render/surface_patch.hpp"
#include "render/system_mesh.hpp"
#include "render_fixtures.hpp"
#include "waterline_check.hpp"

namespace buoysim {
namespace {

using test::pixelAt;
using test::Rgb;

constexpr double kBuoyX_m = 55.0;  // syntheticFrame's

// The time in [from, to] (0.1 s steps) at which eta at the buoy is lowest.
double lowestTroughAtTheBuoy(const Model& model, double from_s, double to_s) {
  double lowest_s = from_s;
  for (double t_s = from_s; t_s <= to_s; t_s += 0.1) {
    if (model.ocean.elevation_m(kBuoyX_m, 0.0, t_s) < model.ocean.elevation_m(kBuoyX_m, 0.0, lowest_s)) lowest_s = t_s;
  }
  return lowest_s;
}

// The picture's columns [x0, x1) that the buoy (hull and mast, with a margin) covers.
std::pair<double, double> buoyColumns(const Model& model, const Frame& frame, const CameraView& view, int width,
                                      int height) {
  double x0 = 1e9, x1 = -1e9;
  const Eigen::Vector3f bottom = nodePosition(frame, 0);
  const auto top = static_cast<float>(model.buoy.height_m + model.buoy.mastHeight_m + 0.5);
  for (const float dy : {0.0f, top}) {
    for (const float side : {-1.5f, 1.5f}) {
      for (const Eigen::Vector3f& across : {Eigen::Vector3f(Eigen::Vector3f::UnitX()), Eigen::Vector3f(Eigen::Vector3f::UnitZ())}) {
        const float px = view.toPixel(bottom + Eigen::Vector3f(0.0f, dy, 0.0f) + side * across, width, height).x();
        x0 = std::min(x0, static_cast<double>(px));
        x1 = std::max(x1, static_cast<double>(px));
      }
    }
  }
  return {x0 - 4.0, x1 + 4.0};
}

double horizonRow(const CameraView& view, int height) { return 0.5 * (1.0 - view.horizonNdcY()) * height; }

// A frame drawn with the sea's relief and without it, the view of the first, and the
// pictures' paths (saved for inspection under `name`).
struct ReliefPair {
  RgbaImage relief, flat;
  CameraView view;
  NdcRows smoothed;  // the relief picture's
  std::string pictures;
};
ReliefPair withAndWithoutRelief(const Model& model, RenderSettings picture, const Frame& frame, const std::string& name) {
  FrameRenderer relief(model, picture, "test", frame);
  picture.seaRelief = false;
  FrameRenderer flat(model, picture, "test", frame);
  ReliefPair pair{relief.render(frame), flat.render(frame), relief.viewOf(frame), relief.smoothedRows(), ""};
  pair.pictures = test::savedForInspection(pair.relief, name + "_relief") + " and " +
                  test::savedForInspection(pair.flat, name + "_flat");
  return pair;
}

// A low camera over a storm, the buoy in a trough: the crests around stand above the eye,
// so the sea covers rows above the mean surface's horizon (where the flat sea ends) in many
// columns; with the relief switched off it covers none, and the band below differs.
TEST(SeaRelief, CrestsRiseAboveTheMeanSurfacesHorizon) {
  const Model model(test::stormModelDef());
  const Frame frame = test::syntheticFrame(model, lowestTroughAtTheBuoy(model, 100.0, 200.0));
  const ReliefPair pair = withAndWithoutRelief(model, test::followPicture(640, 360, 1.0, 40.0), frame, "horizon");
  const RgbaImage &reliefImage = pair.relief, &flatImage = pair.flat;
  const CameraView& view = pair.view;
  const std::string& pictures = pair.pictures;
  const int w = reliefImage.width, h = reliefImage.height;
  const double horizon = horizonRow(view, h);
  ASSERT_GT(horizon, 40.0);
  ASSERT_LT(horizon, h - 40.0);
  const auto [buoy0, buoy1] = buoyColumns(model, frame, view, w, h);
  // Sea above the horizon: a pixel 3 to 12 rows above it (beyond the horizon's own blend)
  // much darker than the sky there in the flat picture.
  const auto seaAbove = [&](const RgbaImage& image, int x) {
    for (double row = horizon - 12.0; row <= horizon - 3.0; row += 1.0) {
      if (pixelAt(image, x, row).luminance() < pixelAt(flatImage, x, row).luminance() - 30.0) return true;
    }
    return false;
  };
  int columns = 0, crestColumns = 0, flatCrestColumns = 0;
  double bandDifference = 0.0;
  int bandPixels = 0;
  for (int x = 4; x < static_cast<int>(0.85 * w); ++x) {
    if (x >= buoy0 && x <= buoy1) continue;
    ++columns;
    if (seaAbove(reliefImage, x)) ++crestColumns;
    if (seaAbove(flatImage, x)) ++flatCrestColumns;
    for (double row = horizon + 2.0; row < horizon + 22.0; row += 1.0) {
      bandDifference += test::distance(pixelAt(reliefImage, x, row), pixelAt(flatImage, x, row));
      ++bandPixels;
    }
  }
  EXPECT_GT(crestColumns, columns / 10) << crestColumns << " of " << columns << " in " << pictures;
  EXPECT_EQ(flatCrestColumns, 0) << pictures;
  EXPECT_GT(bandDifference / bandPixels, 20.0) << "the band below the horizon, in " << pictures;
}

// The low camera's storm again. Every crest that stands above the mean surface's horizon
// lies within the rows whose background is smoothed (its outline against the sky would
// otherwise step in whole background pixels), which reach from under the horizon to no
// more than a few rows above the highest crest; crests that stand higher than the eye are
// lit as the sea in front of them is (their faces towards the eye, seen from the air), not
// coloured as the surface's underside seen from under water. An eye high above the sea
// smooths no rows.
TEST(SeaRelief, CrestsAboveTheHorizonAreSmoothedAndLitAsTheSeaBelowThem) {
  const Model model(test::stormModelDef());
  const Frame frame = test::syntheticFrame(model, lowestTroughAtTheBuoy(model, 100.0, 200.0));
  const ReliefPair pair = withAndWithoutRelief(model, test::followPicture(1280, 720, 1.0, 40.0), frame, "skyline");
  const int w = pair.relief.width, h = pair.relief.height;
  const double horizon = horizonRow(pair.view, h);
  const auto [buoy0, buoy1] = buoyColumns(model, frame, pair.view, w, h);
  double highestCrest = horizon;
  Eigen::Vector3d crestColour = Eigen::Vector3d::Zero(), seaColour = Eigen::Vector3d::Zero();
  int crestPixels = 0, seaPixels = 0;
  const auto colour = [](const Rgb& c) { return Eigen::Vector3d(c.r, c.g, c.b); };
  for (int x = 4; x < static_cast<int>(0.85 * w); ++x) {
    if (x >= buoy0 && x <= buoy1) continue;
    for (double row = 2.0; row < horizon - 3.0; row += 1.0) {
      if (pixelAt(pair.relief, x, row).luminance() < pixelAt(pair.flat, x, row).luminance() - 30.0) {
        highestCrest = std::min(highestCrest, row);
        // Wholly inside the crest (not on its outline): the pixel above is crest too.
        if (pixelAt(pair.relief, x, row - 1.0).luminance() < pixelAt(pair.flat, x, row - 1.0).luminance() - 30.0) {
          crestColour += colour(pixelAt(pair.relief, x, row));
          ++crestPixels;
        }
      }
    }
    for (double row = horizon + 2.0; row < horizon + 6.0; row += 1.0) {
      seaColour += colour(pixelAt(pair.relief, x, row));
      ++seaPixels;
    }
  }
  ASSERT_LT(highestCrest, horizon - 3.0) << pair.pictures;
  ASSERT_GT(crestPixels, 100) << crestPixels << " in " << pair.pictures;
  ASSERT_FALSE(pair.smoothed.empty()) << pair.pictures;
  const double bandTop = 0.5 * (1.0 - pair.smoothed.top) * h, bandBottom = 0.5 * (1.0 - pair.smoothed.bottom) * h;
  EXPECT_LE(bandTop, highestCrest) << pair.pictures;
  EXPECT_GE(bandTop, highestCrest - 16.0) << pair.pictures;  // its margin: 2 background rows, 5 pixels
  EXPECT_GT(bandBottom, horizon) << pair.pictures;
  const double difference = (crestColour / crestPixels - seaColour / seaPixels).norm();
  EXPECT_LT(difference, 20.0) << "crests " << (crestColour / crestPixels).transpose() << ", sea "
                              << (seaColour / seaPixels).transpose() << " in " << pair.pictures;

  FrameRenderer high(model, test::followPicture(320, 180, 30.0, 40.0), "test", frame);
  high.render(frame);
  EXPECT_TRUE(high.smoothedRows().empty());
}

// The hull's waterline in the picture, where its yellow gives way down the hull's face
// towards the camera, is the simulated elevation there, within a pixel (1.2 cm here), at a
// time when the two readings of the storm's waves differ at the buoy by many pixels.
TEST(SeaRelief, TheHullsWaterlineIsTheSimulatedElevation) {
  const Model model(test::stormModelDef());
  const Frame reference = test::syntheticFrame(model, 0.0);
  // The time of the largest offset between the drawn surface without the hold and eta.
  const SurfaceField field = oceanSurface(model.ocean);
  SurfacePatch free(field, systemBounds(model, reference, field.amplitude_m));
  double t_s = 100.0, largest_m = 0.0;
  for (double at_s = 100.0; at_s <= 160.0; at_s += 1.0) {
    free.advance(at_s);
    const double offset_m = std::abs(free.drawnElevation_m(kBuoyX_m, 0.0) - model.ocean.elevation_m(kBuoyX_m, 0.0, at_s));
    if (offset_m > largest_m) largest_m = offset_m, t_s = at_s;
  }
  const Frame frame = test::syntheticFrame(model, t_s);
  FrameRenderer renderer(model, test::followPicture(1280, 720, 10.0, 12.0), "test", reference);
  const RgbaImage& image = renderer.render(frame);
  const std::string picture = test::savedForInspection(image, "waterline");
  const CameraView view = renderer.viewOf(frame);
  const Eigen::Vector3f axis = nodePosition(frame, 0);
  test::expectWaterlineIsSimulated(model, view, image, {axis.x(), axis.z()},
                                   static_cast<float>(0.5 * model.buoy.diameter_m), t_s, 25.0, largest_m, picture);
}

// The horizon's band (from a little above the mean surface's horizon to a tenth of the
// picture below it) holds no pixel darker than the darkest water in the rest of the sea: at
// grazing incidence the sea reflects more of the sky, not less.
TEST(SeaRelief, NoPixelAlongTheHorizonIsDarkerThanTheSeaBelowIt) {
  const Model model(test::stormModelDef());
  const Frame frame = test::syntheticFrame(model, 150.0);
  for (const double elevation_deg : {2.0, 5.0, 10.0}) {
    FrameRenderer renderer(model, test::followPicture(640, 360, elevation_deg, 40.0), "test", frame);
    const RgbaImage& image = renderer.render(frame);
    const CameraView view = renderer.viewOf(frame);
    const int w = image.width, h = image.height;
    const double horizon = horizonRow(view, h), bandBottom = horizon + 0.1 * h;
    const auto [buoy0, buoy1] = buoyColumns(model, frame, view, w, h);
    double bandDarkest = 1e9, seaDarkest = 1e9;
    for (int x = 2; x < static_cast<int>(0.85 * w); ++x) {
      if (x >= buoy0 && x <= buoy1) continue;
      for (double row = horizon - 10.0; row < bandBottom; row += 1.0) bandDarkest = std::min(bandDarkest, pixelAt(image, x, row).luminance());
      // The sea below the band, left of the rope.
      if (x < 0.4 * w) {
        for (double row = bandBottom; row < h; row += 1.0) seaDarkest = std::min(seaDarkest, pixelAt(image, x, row).luminance());
      }
    }
    EXPECT_GE(bandDarkest, seaDarkest - 2.0) << "at " << elevation_deg << " degrees in "
                                              << test::savedForInspection(image, "horizon_band");
  }
}

// A steep regular wave's crest between the camera and the buoy hides the hull up to the
// height where the line of sight clears it: hull points whose sight line passes well under
// the crest (a Gerstner wave, solved here point by point) show no yellow, points well above
// it do, and with the relief off all of them do.
TEST(SeaRelief, ACrestHidesTheHullBehindIt) {
  ModelDef def = test::paperModelDef();
  def.waves.height_m = 4.0;
  def.waves.period_s = 6.0;
  const Model model(def);
  const double k = model.ocean.waveNumber_rad_m(), omega = model.ocean.angularFrequency_rad_s();
  const double a = 2.0, coth = 1.0 / std::tanh(k * model.ocean.depth_m());
  // A crest a quarter of a wave from the buoy towards the camera (at +X): the buoy on the
  // slope behind it, at eta ~ 0.
  const double crestX_m = kBuoyX_m + 0.25 * 2.0 * std::numbers::pi / k;
  const double t_s = (k * crestX_m + 2.0 * std::numbers::pi * 10.0) / omega;
  const Frame frame = test::syntheticFrame(model, t_s);
  RenderSettings picture = test::followPicture(640, 360, 3.0, 40.0);
  picture.camera.azimuth_deg = 90.0;  // the camera at +X of the buoy
  const ReliefPair pair = withAndWithoutRelief(model, picture, frame, "crest");
  const RgbaImage &reliefImage = pair.relief, &flatImage = pair.flat;
  const CameraView& view = pair.view;
  const std::string& pictures = pair.pictures;
  // The Gerstner surface's height above X (its mean level put back, as drawn).
  const auto surface = [&](double x_m) {
    return test::gerstnerElevation_m(a, k, omega, coth, x_m, t_s, 0.5 * k * a * a * coth);
  };
  // How far the sight line from the eye to p passes above the water at its lowest (< 0: under).
  const auto clearance = [&](const Eigen::Vector3f& p) {
    double lowest = 1e9;
    for (int i = 1; i < 200; ++i) {
      const Eigen::Vector3f q = p + (view.eye_m - p) * (static_cast<float>(i) / 200.0f);
      if (std::abs(q.x() - kBuoyX_m) < 8.0) continue;  // the hull's own water, held on its waterline
      lowest = std::min(lowest, static_cast<double>(q.y()) - surface(q.x()));
    }
    return lowest;
  };
  const Eigen::Vector3f bottom = nodePosition(frame, 0);
  const auto radius_m = static_cast<float>(0.5 * model.buoy.diameter_m);
  int hidden = 0, shown = 0;
  for (float up_m = 0.5f; up_m < static_cast<float>(model.buoy.height_m) - 0.2f; up_m += 0.1f) {
    const Eigen::Vector3f onHull = bottom + Eigen::Vector3f(radius_m, up_m, 0.0f);
    if (onHull.y() < model.ocean.elevation_m(kBuoyX_m, 0.0, t_s) + 0.2) continue;  // dry hull only
    const Eigen::Vector2f at = view.toPixel(onHull, reliefImage.width, reliefImage.height);
    const Rgb seen = pixelAt(reliefImage, at.x(), at.y()), unhidden = pixelAt(flatImage, at.x(), at.y());
    const bool yellow = seen.r > 150.0 && seen.b < 0.6 * seen.r;
    EXPECT_TRUE(unhidden.r > 150.0 && unhidden.b < 0.6 * unhidden.r) << "relief off, " << up_m << " m up, in " << pictures;
    const double clear_m = clearance(onHull);
    if (clear_m < -0.3) {
      EXPECT_FALSE(yellow) << up_m << " m up the hull, sight line " << clear_m << " m under the crest, in " << pictures;
      ++hidden;
    } else if (clear_m > 0.3) {
      EXPECT_TRUE(yellow) << up_m << " m up the hull, sight line " << clear_m << " m above the crest, in " << pictures;
      ++shown;
    }
  }
  EXPECT_GT(hidden, 3) << pictures;
  EXPECT_GT(shown, 3) << pictures;
}

// The ring of foam round the hull: present at rest, whiter when the hull moves through the
// surface (its heave against the water's rise).
TEST(SeaRelief, TheHullsFoamRingGrowsWithItsHeaveThroughTheSurface) {
  const Model model(test::paperModelDef());
  Frame still = test::syntheticFrame(model, 130.0);
  const double rise_m_s =
      (model.ocean.elevation_m(kBuoyX_m, 0.0, 130.05) - model.ocean.elevation_m(kBuoyX_m, 0.0, 129.95)) / 0.1;
  still.nodeVelocityZ_m_s.assign(static_cast<std::size_t>(still.nodeCount()), -rise_m_s);  // moving with the water
  Frame heaving = still;
  heaving.nodeVelocityZ_m_s[0] = -rise_m_s - 1.5;  // rising 1.5 m/s faster than the water
  FrameRenderer renderer(model, test::testPicture(1280, 720, 4, ViewPreset::Top), "test", still);
  const RgbaImage stillImage = renderer.render(still);
  const RgbaImage heavingImage = renderer.render(heaving);
  const CameraView view = renderer.viewOf(still);
  const Eigen::Vector3f axis = nodePosition(still, 0);
  const float metre_px = (view.toPixel(axis + Eigen::Vector3f::UnitZ(), 1280, 720) - view.toPixel(axis, 1280, 720)).norm();
  const auto radius_m = static_cast<float>(0.5 * model.buoy.diameter_m);
  // Mean luminance over an annulus just outside the hull.
  const auto ring = [&](const RgbaImage& image, float inner_m, float outer_m) {
    double sum = 0.0;
    int count = 0;
    const Eigen::Vector2f centre = view.toPixel(axis, image.width, image.height);
    for (float dz = -outer_m; dz <= outer_m; dz += 0.05f) {
      for (float dx = -outer_m; dx <= outer_m; dx += 0.05f) {
        const float r = std::hypot(dx, dz);
        if (r < inner_m || r > outer_m) continue;
        sum += pixelAt(image, centre.x() + dz * metre_px, centre.y() - dx * metre_px).luminance();
        ++count;
      }
    }
    return sum / count;
  };
  const std::string pictures =
      test::savedForInspection(stillImage, "ring_still") + " and " + test::savedForInspection(heavingImage, "ring_heaving");
  const double stillRing = ring(stillImage, radius_m + 0.05f, 1.6f * radius_m);
  const double heavingRing = ring(heavingImage, radius_m + 0.05f, 1.6f * radius_m);
  const double openWater = ring(stillImage, 4.0f * radius_m, 5.0f * radius_m);
  EXPECT_GT(stillRing, openWater + 5.0) << pictures;
  EXPECT_GT(heavingRing, stillRing + 15.0) << pictures;
}

// A low follow camera over a crest stays above it.
TEST(SeaRelief, ALowCameraStaysAboveTheSea) {
  const Model model(test::stormModelDef());
  const Frame reference = test::syntheticFrame(model, 0.0);
  FrameRenderer renderer(model, test::followPicture(320, 180, 0.5, 40.0), "test", reference);
  int lifted = 0;
  for (double t_s = 100.0; t_s < 200.0; t_s += 0.5) {
    const Frame frame = test::syntheticFrame(model, t_s);
    const CameraView view = renderer.viewOf(frame);
    const double below_m = model.ocean.elevation_m(view.eye_m.x(), view.eye_m.z(), t_s);
    EXPECT_GE(view.eye_m.y(), below_m + 0.999) << "at t = " << t_s;
    // Still looking at the buoy.
    EXPECT_LT(view.toNdc(buoyCentre(model, frame)).norm(), 1e-3f);
    if (view.eye_m.y() > buoyCentre(model, frame).y() + 40.0f * std::sin(0.5f * std::numbers::pi_v<float> / 180.0f) + 1e-3f)
      ++lifted;
  }
  EXPECT_GT(lifted, 0) << "some crest passed under the eye";
}

}  // namespace
}  // namespace buoysim
