// A spar buoy drawn at the pose its frame records (render/spar_mesh.hpp): the drawn storm sea
// meeting its float where the simulated elevation at its axis says, the lit lantern where
// the camera projects the posed lantern, a tilted frame differing from an upright one only
// where the spar leans (and in the HUD's tilt), the tilt in the HUD for a spar only, and the
// lantern lit and dark as its character says over a period. The frames are made by hand, with
// the axis worked out here from the Euler angles, so that no solver is involved.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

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

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kKeelX_m = 50.0, kKeelZ_m = 4.7;  // the spar's keel (and padeye), 4.7 m deep
constexpr double kLightHeight_m = 9.2;

// scenes/spar.yaml's spar on the paper's rope and clump, in still water (the picture then
// changes with time only in the wind's ripples), its lantern's character given.
ModelDef sparModelDef(const std::string& character) {
  ModelDef def = test::paperModelDef();
  def.waves.type = WaveType::None;
  def.current.speed_m_s = 0.0;
  BuoyDef& buoy = def.buoy;
  buoy.model = BuoyModelType::Spar;
  buoy.mass_kg = 1000.0;
  buoy.cylinders = {{4.0, 0.35}, {1.6, 1.2}, {3.4, 0.30}};
  buoy.centre_of_mass_m = 1.8;
  buoy.radius_of_gyration_m = 2.2;
  buoy.yaw_radius_of_gyration_m = 0.30;
  buoy.superstructure = {0.8, 1.2, 8.0};
  buoy.light.height_m = kLightHeight_m;
  buoy.light.character = character;
  return def;
}

// The axis up the hull, e = -R z with R = Rz(yaw) Ry(pitch) Rx(roll) (spar_pose.hpp), written
// out: R z = (cy sp cr + sy sr, sy sp cr - cy sr, cp cr).
Vec3 axisOf(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad), cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  return -Vec3(cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr);
}

// The spar with its keel and padeye (padeye_m = 0) at node 0, the chain curving down to the
// anchor at (0, 0, h); the pose's angles in degrees; tilt_deg as recorded (the HUD's reading).
Frame sparFrame(const Model& model, double time_s, double roll_deg, double pitch_deg, double yaw_deg,
                double tilt_deg) {
  Frame frame;
  frame.time_s = time_s;
  const int elements = model.elementCount();
  const double depth_m = model.ocean.depth_m();
  for (int i = 0; i <= elements; ++i) {
    const double s = static_cast<double>(i) / elements;
    frame.nodeX_m.push_back(kKeelX_m * (1.0 - s));
    frame.nodeY_m.push_back(0.0);
    frame.nodeZ_m.push_back(kKeelZ_m + (depth_m - kKeelZ_m) * std::pow(s, 0.7));
  }
  for (int e = 0; e < elements; ++e) {
    frame.elementTension_N.push_back(2600.0 - 800.0 * (e + 0.5) / elements);
    frame.elementStrain.push_back(1e-4);
  }
  Frame::Spar spar;
  spar.angles_rad = {roll_deg * kDegree, pitch_deg * kDegree, yaw_deg * kDegree};
  spar.keel_m = {kKeelX_m, 0.0, kKeelZ_m};
  const Vec3 axis = axisOf(spar.angles_rad[0], spar.angles_rad[1], spar.angles_rad[2]);
  spar.axis = {axis.x(), axis.y(), axis.z()};
  spar.tilt_deg = tilt_deg;
  frame.spar = spar;
  return frame;
}

double tiltOf(double roll_deg, double pitch_deg) {
  return std::acos(std::cos(roll_deg * kDegree) * std::cos(pitch_deg * kDegree)) / kDegree;
}

// The lantern's centre in the world, from the frame's keel and axis.
Eigen::Vector3f lanternOf(const Frame& frame) {
  const Frame::Spar& spar = *frame.spar;
  const Vec3 keel(spar.keel_m[0], spar.keel_m[1], spar.keel_m[2]), axis(spar.axis[0], spar.axis[1], spar.axis[2]);
  return worldPoint(keel + kLightHeight_m * axis);
}

// A fixed view of the buoy from 35 m, so that frames of different poses share their framing.
RenderSettings closeView(int width, int height) {
  RenderSettings settings = test::testPicture(width, height, 4, ViewPreset::Perspective);
  settings.camera.autoTarget = false;
  settings.camera.targetX_m = kKeelX_m;
  settings.camera.targetZ_down_m = -2.0;
  settings.camera.distance_m = 35.0;
  return settings;
}

// Whether a pixel changed between two pictures of the same size.
bool changed(const RgbaImage& a, const RgbaImage& b, int x, int y) {
  const std::uint8_t* p = a.pixel(x, y);
  const std::uint8_t* q = b.pixel(x, y);
  return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 6;
}

// The HUD's top-right panel (time, top tension and tilt), generously.
bool inReadoutPanel(int x, int y, const RgbaImage& image) { return x > image.width / 2 && y < image.height / 5; }

TEST(SparRender, LitLanternIsWhereTheCameraProjectsThePosedLantern) {
  const Model lit(sparModelDef("F")), dark(sparModelDef("Fl 5s"));  // Fl 5s is dark at t = 2.5 s
  ASSERT_FALSE(dark.spar.lightCharacter.isOn(2.5));
  const Frame frame = sparFrame(lit, 2.5, 12.0, -18.0, 35.0, tiltOf(12.0, -18.0));
  const RenderSettings settings = test::testPicture(1280, 720, 4, ViewPreset::Follow);
  FrameRenderer litRenderer(lit, settings, "test", frame);
  FrameRenderer darkRenderer(dark, settings, "test", frame);
  const RgbaImage litImage = litRenderer.render(frame);
  const RgbaImage& darkImage = darkRenderer.render(frame);
  const auto pictures = [&] {  // saved only for a failure's message
    return test::savedForInspection(litImage, "spar_lantern_lit") + " and " +
           test::savedForInspection(darkImage, "spar_lantern_dark");
  };
  const CameraView view = litRenderer.viewOf(frame);
  const Eigen::Vector2f lantern = view.toPixel(lanternOf(frame), litImage.width, litImage.height);
  // The glow and the lamp's own light: where the pictures differ, weighted by how much (blue:
  // the glow adds less than the lamp's yellow hull and the sea leave room for, so nothing clips).
  double weight = 0.0, sumX = 0.0, sumY = 0.0;
  for (int y = 0; y < litImage.height; ++y) {
    for (int x = 0; x < litImage.width; ++x) {
      const double added = static_cast<double>(litImage.pixel(x, y)[2]) - darkImage.pixel(x, y)[2];
      if (added <= 0.0) continue;
      weight += added;
      sumX += added * (x + 0.5);
      sumY += added * (y + 0.5);
    }
  }
  ASSERT_GT(weight, 1000.0) << "no glow in " << pictures();
  const Eigen::Vector2f glow(static_cast<float>(sumX / weight), static_cast<float>(sumY / weight));
  EXPECT_LT((glow - lantern).norm(), 1.0f) << "glow at " << glow.transpose() << ", lantern projected at "
                                           << lantern.transpose() << " in " << pictures();
  EXPECT_GT(pixelAt(litImage, lantern.x(), lantern.y()).luminance(), 200.0) << pictures();
  EXPECT_LT(pixelAt(darkImage, lantern.x(), lantern.y()).luminance(), 150.0) << pictures();
}

TEST(SparRender, TiltedFrameDiffersFromTheUprightOneWhereTheSparLeans) {
  const Model model(sparModelDef("F"));
  const Frame upright = sparFrame(model, 3.0, 0.0, 0.0, 0.0, 0.0);
  const Frame tilted = sparFrame(model, 3.0, 15.0, -15.0, 20.0, tiltOf(15.0, -15.0));
  FrameRenderer renderer(model, closeView(960, 540), "test", upright);
  const RgbaImage uprightImage = renderer.render(upright);
  const RgbaImage& tiltedImage = renderer.render(tilted);
  const auto pictures = [&] {
    return test::savedForInspection(uprightImage, "spar_upright") + " and " +
           test::savedForInspection(tiltedImage, "spar_tilted");
  };
  const CameraView view = renderer.viewOf(upright);
  // Where either spar is drawn: its axis from the keel to above the lantern, widened by the
  // float's foam and the lantern's glow (2 m).
  Eigen::Vector2f low(1e9f, 1e9f), high(-1e9f, -1e9f);
  for (const Frame* frame : {&upright, &tilted}) {
    const Frame::Spar& spar = *frame->spar;
    const Vec3 keel(spar.keel_m[0], spar.keel_m[1], spar.keel_m[2]), axis(spar.axis[0], spar.axis[1], spar.axis[2]);
    for (const double s_m : {0.0, kLightHeight_m + 0.5}) {
      for (const Vec3& across : {Vec3(2, 0, 0), Vec3(-2, 0, 0), Vec3(0, 2, 0), Vec3(0, -2, 0), Vec3(0, 0, 2),
                                 Vec3(0, 0, -2)}) {
        const Eigen::Vector2f p = view.toPixel(worldPoint(keel + s_m * axis + across), tiltedImage.width,
                                               tiltedImage.height);
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
    }
  }
  int outside = 0, inside = 0;
  for (int y = 0; y < tiltedImage.height; ++y) {
    for (int x = 0; x < tiltedImage.width; ++x) {
      if (!changed(uprightImage, tiltedImage, x, y)) continue;
      const Eigen::Vector2f at(static_cast<float>(x), static_cast<float>(y));
      const bool onSpar = (at.array() >= low.array() - 2.0f).all() && (at.array() <= high.array() + 2.0f).all();
      if (onSpar) ++inside;
      else if (!inReadoutPanel(x, y, tiltedImage)) ++outside;
    }
  }
  EXPECT_EQ(outside, 0) << "pixels changed away from the spar in " << pictures();
  EXPECT_GT(inside, 200) << pictures();
  // The lantern went where the tilt took it: lit there now, and no longer where it stood.
  const Eigen::Vector2f was = view.toPixel(lanternOf(upright), tiltedImage.width, tiltedImage.height);
  const Eigen::Vector2f is = view.toPixel(lanternOf(tilted), tiltedImage.width, tiltedImage.height);
  ASSERT_GT((is - was).norm(), 20.0f) << "the tilt moves the lantern far enough to tell";
  EXPECT_GT(pixelAt(tiltedImage, is.x(), is.y()).luminance(), 200.0) << pictures();
  EXPECT_TRUE(changed(uprightImage, tiltedImage, static_cast<int>(was.x()), static_cast<int>(was.y()))) << pictures();
}

// The framing's box holds the spar as it leans in the reference frame, from its keel to above
// its lantern, and a buoy position given for the video's extremes with the spar standing there.
TEST(SparRender, BoundsHoldTheSparAtItsPose) {
  const Model model(sparModelDef("F"));
  const Frame tilted = sparFrame(model, 0.0, 25.0, 0.0, 0.0, 25.0);  // rolled 25 degrees: leaning towards +Y
  const Eigen::Vector3f keel = worldPoint(Vec3(kKeelX_m, 0.0, kKeelZ_m)), lantern = lanternOf(tilted);
  ASSERT_GT(lantern.z(), 3.8f) << "9.2 m sin 25 deg towards +Y (the world's +z)";
  const auto holds = [](const SystemBounds& bounds, const Eigen::Vector3f& p) {
    return (p.array() >= bounds.min_m.array()).all() && (p.array() <= bounds.max_m.array()).all();
  };
  const SystemBounds bounds = systemBounds(model, tilted, 0.5);
  EXPECT_TRUE(holds(bounds, keel));
  EXPECT_TRUE(holds(bounds, lantern + Eigen::Vector3f(0.0f, 0.15f, 0.0f)));
  // On the side it leans to, the box reaches past the lantern by the float's radius and the
  // waves' 0.5 m, no further than that beyond the spar's top (0.15 m above the lantern).
  EXPECT_GT(bounds.max_m.z(), lantern.z() + 0.6f);
  EXPECT_LT(bounds.max_m.z(), lantern.z() + 0.15f + 0.6f + 0.5f + 0.05f);
  // A buoy position among the video's extremes: the spar stands there at the same attitude.
  const Eigen::Vector3f extreme = worldPoint(Vec3(80.0, 30.0, kKeelZ_m));
  const SystemBounds widened = systemBounds(model, tilted, 0.5, std::vector<Eigen::Vector3f>{extreme});
  EXPECT_TRUE(holds(widened, extreme + (lantern - keel)));
  EXPECT_FALSE(holds(bounds, extreme + (lantern - keel)));
}

// The follow camera orbits where the spar's axis pierces the water (here the still sea's level,
// Z = 0), so that the hull above and below it stays in the picture however tall the spar.
TEST(SparRender, FollowCameraCentresTheWaterline) {
  const Model model(sparModelDef("F"));
  const Frame upright = sparFrame(model, 3.0, 0.0, 0.0, 0.0, 0.0);
  FrameRenderer renderer(model, test::testPicture(960, 540, 4, ViewPreset::Follow), "test", upright);
  for (const Frame& frame : {upright, sparFrame(model, 3.0, 10.0, 20.0, -40.0, tiltOf(10.0, 20.0))}) {
    const Frame::Spar& spar = *frame.spar;
    const Vec3 keel(spar.keel_m[0], spar.keel_m[1], spar.keel_m[2]), axis(spar.axis[0], spar.axis[1], spar.axis[2]);
    const CameraView view = renderer.viewOf(frame);
    const Vec3 waterline = keel + (keel.z() / -axis.z()) * axis;
    EXPECT_LT(view.toNdc(worldPoint(waterline)).norm(), 1e-4f) << "tilt " << spar.tilt_deg;
    for (const double s_m : {0.0, kLightHeight_m})
      EXPECT_LT(view.toNdc(worldPoint(keel + s_m * axis)).cwiseAbs().maxCoeff(), 0.5f) << "tilt " << spar.tilt_deg;
  }
}

// The tilt is read out beside the top tension for a spar, and for nothing else: frames that
// differ only in their recorded tilt differ only in the readout panel for a spar, and not at
// all for the point buoy (whose model never makes a Spar record: one given by hand is ignored).
TEST(SparRender, HudShowsTheTiltOfASparOnly) {
  const Model spar(sparModelDef("F"));
  FrameRenderer sparRenderer(spar, test::testPicture(960, 540), "test", sparFrame(spar, 3.0, 0.0, 0.0, 0.0, 3.0));
  const RgbaImage three = sparRenderer.render(sparFrame(spar, 3.0, 0.0, 0.0, 0.0, 3.0));
  const RgbaImage& twentySeven = sparRenderer.render(sparFrame(spar, 3.0, 0.0, 0.0, 0.0, 27.0));
  const auto pictures = [&] {
    return test::savedForInspection(three, "spar_hud_tilt3") + " and " +
           test::savedForInspection(twentySeven, "spar_hud_tilt27");
  };
  int inPanel = 0, elsewhere = 0;
  for (int y = 0; y < three.height; ++y) {
    for (int x = 0; x < three.width; ++x) {
      if (changed(three, twentySeven, x, y)) ++(inReadoutPanel(x, y, three) ? inPanel : elsewhere);
    }
  }
  EXPECT_GT(inPanel, 20) << pictures();
  EXPECT_EQ(elsewhere, 0) << pictures();

  const Model point(test::paperModelDef());
  Frame pointFrame = test::syntheticFrame(point, 3.0);
  FrameRenderer pointRenderer(point, test::testPicture(960, 540), "test", pointFrame);
  pointFrame.spar = sparFrame(spar, 3.0, 0.0, 0.0, 0.0, 3.0).spar;
  const RgbaImage pointThree = pointRenderer.render(pointFrame);
  pointFrame.spar->tilt_deg = 27.0;
  EXPECT_TRUE(pointRenderer.render(pointFrame).pixels == pointThree.pixels);
}

// A scene with wind says so under the sea state, on a line of its own in the title's panel:
// the frame with wind differs from the one without there, and nowhere else (the wind moves
// nothing in a frame given by hand).
TEST(SparRender, HudShowsTheWindWhenItBlows) {
  ModelDef windy = sparModelDef("F");
  windy.wind.speed_m_s = 20.0;
  windy.wind.direction_deg = 45.0;
  const Model still(sparModelDef("F")), blown(windy);
  const Frame frame = sparFrame(still, 3.0, 0.0, 0.0, 0.0, 0.0);
  FrameRenderer stillRenderer(still, test::testPicture(960, 540), "test", frame);
  FrameRenderer blownRenderer(blown, test::testPicture(960, 540), "test", frame);
  const RgbaImage calm = stillRenderer.render(frame);
  const RgbaImage& windyImage = blownRenderer.render(frame);
  int inTitlePanel = 0, elsewhere = 0;
  for (int y = 0; y < calm.height; ++y) {
    for (int x = 0; x < calm.width; ++x) {
      if (changed(calm, windyImage, x, y)) ++(x < calm.width / 2 && y < calm.height / 4 ? inTitlePanel : elsewhere);
    }
  }
  const std::string pictures =
      test::savedForInspection(calm, "spar_hud_calm") + " and " + test::savedForInspection(windyImage, "spar_hud_wind");
  EXPECT_GT(inTitlePanel, 200) << pictures;
  EXPECT_EQ(elsewhere, 0) << pictures;
}

// Fl(2) 10s: flashes over [0, 0.5) and [1.5, 2) s of each 10 s (light_character.hpp's lengths);
// the lamp and its glow show then, and only then.
TEST(SparRender, LanternFollowsItsCharacterOverAPeriod) {
  const Model model(sparModelDef("Fl(2) 10s"));
  const Frame reference = sparFrame(model, 0.0, 0.0, 0.0, 0.0, 0.0);
  FrameRenderer renderer(model, test::testPicture(960, 540, 4, ViewPreset::Follow), "test", reference);
  const CameraView view = renderer.viewOf(reference);
  const RgbaImage& first = renderer.render(reference);
  const Eigen::Vector2f lamp = view.toPixel(lanternOf(reference), first.width, first.height);
  // Beside the lamp, 8 pixels out: glow, but no lamp.
  const Eigen::Vector2f beside = lamp + Eigen::Vector2f(8.0f, 0.0f);
  struct Sample {
    double t_s;
    bool on;
  };
  const Sample samples[] = {{0.05, true},  {0.45, true},  {0.55, false}, {1.2, false}, {1.55, true},
                            {1.95, true},  {2.05, false}, {5.0, false},  {9.9, false}, {10.25, true}};
  double darkBeside = 0.0;
  std::vector<double> litBeside;
  for (const Sample& sample : samples) {
    const Frame frame = sparFrame(model, sample.t_s, 0.0, 0.0, 0.0, 0.0);
    const RgbaImage& image = renderer.render(frame);
    const double lampLuminance = pixelAt(image, lamp.x(), lamp.y()).luminance();
    const auto where = [&] {
      return "t = " + std::to_string(sample.t_s) + " s in " +
             test::savedForInspection(image, "spar_character_" + std::to_string(sample.t_s));
    };
    if (sample.on) {
      EXPECT_GT(lampLuminance, 200.0) << where();
      litBeside.push_back(pixelAt(image, beside.x(), beside.y()).luminance());
    } else {
      EXPECT_LT(lampLuminance, 150.0) << where();
      darkBeside = std::max(darkBeside, pixelAt(image, beside.x(), beside.y()).luminance());
    }
  }
  for (const double luminance : litBeside) EXPECT_GT(luminance, darkBeside + 40.0) << "the glow beside the lamp";
}

// In a storm the drawn sea (the Lagrangian reading of the waves, lagrangian_surface.hpp) and the
// simulated elevation differ by decimetres; the renderer holds the drawn sea on the simulation's
// where the spar's axis meets it, as it does at the point buoy's node. The float's waterline in
// the picture, down its face towards the camera, is the simulated elevation within a pixel and a
// half, at a time when the two readings differ there by many pixels and the sea stands on the
// float (its 1.6 m from 0.7 m below the mean surface).
TEST(SparRender, TheDrawnSeaMeetsTheFloatWhereTheSimulationSays) {
  ModelDef def = sparModelDef("F");
  def.waves = test::stormModelDef().waves;
  const Model model(def);
  const Frame reference = sparFrame(model, 0.0, 0.0, 0.0, 0.0, 0.0);
  const SurfaceField field = oceanSurface(model.ocean);
  SurfacePatch free(field, systemBounds(model, reference, field.amplitude_m));
  double t_s = -1.0, largest_m = 0.0;
  for (double at_s = 100.0; at_s <= 200.0; at_s += 1.0) {
    free.advance(at_s);
    const double eta_m = model.ocean.elevation_m(kKeelX_m, 0.0, at_s);
    const double offset_m = std::abs(free.drawnElevation_m(kKeelX_m, 0.0) - eta_m);
    if (eta_m > -0.4 && eta_m < 0.6 && offset_m > largest_m) largest_m = offset_m, t_s = at_s;
  }
  ASSERT_GT(t_s, 0.0) << "a time when the sea stands on the float";
  const Frame frame = sparFrame(model, t_s, 0.0, 0.0, 0.0, 0.0);
  FrameRenderer renderer(model, test::followPicture(1280, 720, 10.0, 12.0), "test", reference);
  const RgbaImage& image = renderer.render(frame);
  const std::string saved = test::savedForInspection(image, "spar_waterline");
  const CameraView view = renderer.viewOf(frame);
  test::expectWaterlineIsSimulated(model, view, image, {static_cast<float>(kKeelX_m), 0.0f}, 0.6f, t_s, 12.0,
                                   largest_m, saved);
}

// A spar heeled in a storm, seen from a low follow camera: its submerged tail shows along
// its whole length, unlike the water either side of it (at 80 % of the points along it at
// least: the old rule showed 41 % at the worst time), at every time of a minute of
// waves (crests in front lengthen the rays' paths through the water; only a ray that mostly
// passes through a crest's water, not the tail's own, is hidden, as the dry hull behind that
// crest is).
TEST(SparRender, TheSubmergedTailShowsAlongItsLengthFromALowCamera) {
  ModelDef def = sparModelDef("F");
  def.waves = test::stormModelDef().waves;
  const Model model(def);
  const Frame reference = sparFrame(model, 0.0, 0.0, 0.0, 0.0, 0.0);
  FrameRenderer renderer(model, test::followPicture(640, 360, 8.0, 18.0), "test", reference);
  constexpr double kTailLength_m = 4.0;
  constexpr float kTailRadius_m = 0.175f;
  double leastShown = 1.0, leastAt_s = 0.0;
  std::string leastPicture;
  for (double t_s = 100.0; t_s < 160.0; t_s += 4.0) {
    const Frame frame = sparFrame(model, t_s, 6.0, 8.0, 0.0, tiltOf(6.0, 8.0));
    const RgbaImage& image = renderer.render(frame);
    const CameraView view = renderer.viewOf(frame);
    const Frame::Spar& spar = *frame.spar;
    const Vec3 keel(spar.keel_m[0], spar.keel_m[1], spar.keel_m[2]), axis(spar.axis[0], spar.axis[1], spar.axis[2]);
    int samples = 0, shown = 0;
    // From half a metre above the keel (clear of the chain leaving it) to under the float.
    for (double s_m = 0.5; s_m <= kTailLength_m - 0.3; s_m += 0.1) {
      const Eigen::Vector3f onAxis = worldPoint(keel + s_m * axis);
      if (onAxis.y() > model.ocean.elevation_m(onAxis.x(), onAxis.z(), t_s) - 0.3) continue;  // submerged only
      const Eigen::Vector2f at = view.toPixel(onAxis, image.width, image.height);
      const Eigen::Vector2f along = (view.toPixel(worldPoint(keel + (s_m + 0.1) * axis), image.width, image.height) - at).normalized();
      const float radius_px = kTailRadius_m / view.metresPerPixel(onAxis, image.height);
      const Eigen::Vector2f beside = Eigen::Vector2f(-along.y(), along.x()) * std::max(4.0f * radius_px, 5.0f);
      const Rgb tail = pixelAt(image, at.x(), at.y());
      const Rgb left = pixelAt(image, at.x() - beside.x(), at.y() - beside.y());
      const Rgb right = pixelAt(image, at.x() + beside.x(), at.y() + beside.y());
      ++samples;
      if (std::min(test::distance(tail, left), test::distance(tail, right)) > 12.0) ++shown;
    }
    ASSERT_GT(samples, 20) << "at t = " << t_s;
    const double share = static_cast<double>(shown) / samples;
    if (share < leastShown) {
      leastShown = share, leastAt_s = t_s;
      leastPicture = test::savedForInspection(image, "spar_tail");
    }
  }
  EXPECT_GT(leastShown, 0.8) << "at t = " << leastAt_s << " s, in " << leastPicture;
}

}  // namespace
}  // namespace buoysim
