// The MoorDyn reader against the real MoorDyn v2.7.1 sample (tests/data/moordyn, README
// there): the system the input describes, its line output converted to buoysim's frame
// (node 0 the fairlead, node n the anchor, Z down), tensions from the file, and refusals of
// files that are not what they claim, at file:line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <fstream>
#include <string>

#include "core/model/model.hpp"
#include "runs/moordyn_run.hpp"
#include "runs/run_file_error.hpp"

namespace buoysim {
namespace {

const std::filesystem::path kSample = "tests/data/moordyn";
const std::filesystem::path kInput = kSample / "line_sample.txt";
const std::filesystem::path kLine = kSample / "line_sample_Line1.out";

TEST(MoorDynInput, ReadsTheSystemOfTheSample) {
  const MoorDynInput input = readMoorDynInput(kInput);
  ASSERT_EQ(input.lineTypes.size(), 1u);
  EXPECT_EQ(input.lineTypes[0].name, "rope");
  EXPECT_DOUBLE_EQ(input.lineTypes[0].diameter_m, 0.02);
  EXPECT_DOUBLE_EQ(input.lineTypes[0].axialStiffness_N, 2.0e5);
  EXPECT_DOUBLE_EQ(input.lineTypes[0].dragAxial, 0.008);
  ASSERT_EQ(input.points.size(), 2u);
  EXPECT_EQ(input.point(1).attachment, "Fixed");
  EXPECT_DOUBLE_EQ(input.point(1).position_m.z(), -60.0);
  EXPECT_EQ(input.point(2).attachment, "Coupled");
  ASSERT_NE(input.line(1), nullptr);
  EXPECT_EQ(input.line(1)->segments, 20);
  EXPECT_DOUBLE_EQ(input.line(1)->length_m, 70.0);
  EXPECT_DOUBLE_EQ(input.depth_m, 60.0);
  EXPECT_DOUBLE_EQ(input.density_kg_m3, 1025.0);
  EXPECT_TRUE(input.steadyCurrents);
  const auto profile = readMoorDynCurrentProfile(kSample / "current_profile.txt");
  ASSERT_EQ(profile.size(), 4u);
  EXPECT_DOUBLE_EQ(profile.front().depth_m, 0.0);
  EXPECT_DOUBLE_EQ(profile.back().depth_m, 60.0);
  EXPECT_DOUBLE_EQ(profile.back().ux_m_s, 0.5);
  // The seabed per unit contact area, which the scene of a replay keeps in the same units.
  EXPECT_DOUBLE_EQ(input.seabedStiffness_Pa_m, 3.0e6);
  EXPECT_DOUBLE_EQ(input.seabedDamping_Pa_s_m, 3.0e5);
  const SceneDef scene = sceneOfMoorDynLine(input, *input.line(1), 50.0);
  EXPECT_DOUBLE_EQ(scene.model.seabed.stiffness_Pa_m, 3.0e6);
  EXPECT_DOUBLE_EQ(scene.model.seabed.damping_Pa_s_m, 3.0e5);
  // On the sample's 3.5 m segments of 20 mm rope: 3e6 x 0.02 x 3.5 = 2.1e5 N/m per inner node.
  const Model model(scene.model);
  EXPECT_NEAR(model.seabedStiffness_N_m[5], 3.0e6 * 0.02 * 3.5, 1e-6);
  EXPECT_NEAR(model.seabedDamping_Ns_m[5], 3.0e5 * 0.02 * 3.5, 1e-6);
}

TEST(MoorDynRun, LineOutputBecomesFramesFromTheFairleadDownToTheAnchor) {
  const ExternalRun run = readMoorDynRun(kInput, kLine);
  EXPECT_EQ(run.top, TopKind::Fairlead);
  ASSERT_EQ(run.frames.size(), 501u);  // README: 501 data rows, no t = 0 row
  EXPECT_DOUBLE_EQ(run.frames.front().time_s, 0.1);
  EXPECT_DOUBLE_EQ(run.frames.back().time_s, 50.0);
  for (std::size_t k = 1; k < run.frames.size(); ++k) ASSERT_GT(run.frames[k].time_s, run.frames[k - 1].time_s);
  // README: the fairlead follows x = 34 + 0.5 coth(kh) r sin(wt), z = 0.5 r cos(wt), r = 1
  // after the 20 s ramp; node 20 matches it to 5e-7 m. Z is down here.
  const double omega = 2.0 * std::numbers::pi / 10.0, cothKh = 1.0 / std::tanh(0.040859 * 60.0);
  for (const Frame& frame : run.frames) {
    ASSERT_EQ(frame.nodeCount(), 21);
    ASSERT_EQ(frame.elementTension_N.size(), 20u);
    const double t = frame.time_s, r = t < 20.0 ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / 20.0)) : 1.0;
    EXPECT_NEAR(frame.nodeX_m.front(), 34.0 + 0.5 * cothKh * r * std::sin(omega * t), 2e-4) << t;
    EXPECT_NEAR(frame.nodeZ_m.front(), -0.5 * r * std::cos(omega * t), 2e-4) << t;
    EXPECT_EQ(frame.nodeY_m.front(), 0.0);
    EXPECT_NEAR(frame.nodeX_m.back(), 0.0, 1e-9);  // the anchor, at the origin on the seabed
    EXPECT_NEAR(frame.nodeZ_m.back(), 60.0, 1e-9);
  }
  // The first row (README): ~239 N at the fairlead and ~252 N at the anchor; the largest
  // segment tension 915 N at t = 19.4 s; slack segments carry exactly 0.
  const Frame& first = run.frames.front();
  EXPECT_NEAR(first.topTension_N(), 239.0, 5.0);
  EXPECT_NEAR(first.anchorTension_N(), 252.0, 5.0);
  double largest_N = 0.0, at_s = 0.0;
  int slack = 0;
  for (const Frame& frame : run.frames)
    for (const double tension_N : frame.elementTension_N) {
      if (tension_N > largest_N) largest_N = tension_N, at_s = frame.time_s;
      if (tension_N == 0.0) ++slack;
    }
  EXPECT_NEAR(largest_N, 915.0, 1.0);
  EXPECT_NEAR(at_s, 19.4, 1e-9);
  EXPECT_EQ(slack, 816);  // README: 816 of the 10,020 segment values are 0
  // Node 0's tension is segment 20's, the anchor's segment 1's: check by EA strain, as
  // MoorDyn's Te = EA max(St, 0).
  for (std::size_t e = 0; e < 20; ++e)
    EXPECT_NEAR(first.elementTension_N[e], 2.0e5 * std::max(first.elementStrain[e], 0.0), 1e-6 * first.elementTension_N[e] + 1e-3);
  // The scene it is drawn in: MoorDyn's water, no waves, the current, the line.
  EXPECT_DOUBLE_EQ(run.scene.model.water.depth_m, 60.0);
  EXPECT_EQ(run.scene.model.waves.type, WaveType::None);
  EXPECT_EQ(run.scene.model.line.elements, 20);
  EXPECT_EQ(run.scene.model.current.profile, CurrentProfileType::Table);
  EXPECT_DOUBLE_EQ(run.scene.model.current.table.front().speed_m_s, 0.5);
}

// Interpolation between the unevenly spaced rows gives the frames of a video.
TEST(MoorDynRun, FramesAtVideoTimesInterpolateTheRows) {
  const ExternalRun run = readMoorDynRun(kInput, kLine);
  const Frame& a = run.frames[100];
  const Frame& b = run.frames[101];
  const Frame middle = frameAt(run.frames, 0.5 * (a.time_s + b.time_s));
  EXPECT_NEAR(middle.nodeX_m[0], 0.5 * (a.nodeX_m[0] + b.nodeX_m[0]), 1e-12);
  EXPECT_NEAR(middle.elementTension_N[3], 0.5 * (a.elementTension_N[3] + b.elementTension_N[3]), 1e-9);
  EXPECT_EQ(frameAt(run.frames, a.time_s).nodeZ_m, a.nodeZ_m);
  EXPECT_EQ(frameAt(run.frames, -5.0).nodeX_m, run.frames.front().nodeX_m);  // held before the first
}

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("buoysim_test_runs_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string messageOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MoorDynRun, OtherFilesAreRefusedAtFileLineColumn) {
  // The main output file is not a line output.
  EXPECT_NE(messageOf([] { readMoorDynRun(kInput, kSample / "line_sample.out"); }).find("<base>_Line<ID>.out"),
            std::string::npos);
  // A line output of another line than the input has.
  std::ifstream original(kLine);
  std::string header, units, row;
  std::getline(original, header);
  std::getline(original, units);
  std::getline(original, row);
  const auto line2 = writeFile("x_Line2.out", header + "\n" + units + "\n" + row + "\n");
  EXPECT_NE(messageOf([&] { readMoorDynRun(kInput, line2); }).find("line 2 is not in the LINES"), std::string::npos);
  // A row cut short, and a value that is not a number: the file, line and column.
  const auto cut = writeFile("cut_Line1.out", header + "\n" + units + "\n" + row + "\n" + row.substr(0, 200) + "\n");
  const std::string cutMessage = messageOf([&] { readMoorDynRun(kInput, cut); });
  EXPECT_NE(cutMessage.find(cut.string() + ":4:"), std::string::npos) << cutMessage;
  EXPECT_NE(cutMessage.find("a row cut short"), std::string::npos) << cutMessage;
  std::string bad = row;
  bad.replace(bad.find("e+01"), 4, "e+0x");
  const auto garbled = writeFile("bad_Line1.out", header + "\n" + units + "\n" + bad + "\n");
  const std::string badMessage = messageOf([&] { readMoorDynRun(kInput, garbled); });
  EXPECT_NE(badMessage.find(garbled.string() + ":3:"), std::string::npos) << badMessage;
  EXPECT_NE(badMessage.find("expected a number"), std::string::npos) << badMessage;
  // A line file without positions (flag p).
  const auto noPositions = writeFile("np_Line1.out", "      Time            Seg1Te\n       (s)               (N)\n    0.1000   1.0e+00\n");
  EXPECT_NE(messageOf([&] { readMoorDynRun(kInput, noPositions); }).find("Node0px"), std::string::npos);
  // An input file that is not MoorDyn's, and one without a water depth.
  const auto notMoorDyn = writeFile("scene.txt", "name: paper\n");
  EXPECT_NE(messageOf([&] { readMoorDynInput(notMoorDyn); }).find(notMoorDyn.string() + ":1:1: error: expected a MoorDyn input"),
            std::string::npos);
  std::ifstream inputFile(kInput);
  std::string input((std::istreambuf_iterator<char>(inputFile)), std::istreambuf_iterator<char>());
  input.replace(input.find("WtrDpth"), 7, "Depthxx");
  const auto noDepth = writeFile("nodepth.txt", input);
  EXPECT_NE(messageOf([&] { readMoorDynInput(noDepth); }).find("no water depth (WtrDpth)"), std::string::npos);
  // A seabed damping below zero, at its line and column.
  std::string negative = input;
  negative.replace(negative.find("3.0e5      cBot"), 5, "-3e05");
  const auto badDamping = writeFile("cbot.txt", negative);
  const std::string dampingMessage = messageOf([&] { readMoorDynInput(badDamping); });
  EXPECT_NE(dampingMessage.find(badDamping.string() + ":26:1: error: expected a seabed damping >= 0"), std::string::npos)
      << dampingMessage;
}

}  // namespace
}  // namespace buoysim
