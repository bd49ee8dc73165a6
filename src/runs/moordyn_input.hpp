// The parts of a MoorDyn v2 input file that describe what a line output shows: the line
// types, points and lines, and the options for the water (depth, density, gravity, whether a
// steady current profile was read) and the seabed (kBot, cBot). MoorDyn's frame: z UP, z = 0 the still-water level, the
// seabed at z = -WtrDpth. Sections are the lines of dashes with a title ("LINE TYPES",
// "POINTS", "LINES", "OPTIONS"); each table section has a line of column names and one of
// units before its rows. Anything not understood is a RunFileError at file:line:col, never
// a guess.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace buoysim {

struct MoorDynLineType {
  std::string name;
  double diameter_m = 0.0;
  double massPerLength_kg_m = 0.0;
  double axialStiffness_N = 0.0;  // EA
  double damping = 0.0;           // BA (N s), or -zeta when negative
  double dragNormal = 0.0;        // Cd
  double addedMassNormal = 0.0;   // Ca
  double dragAxial = 0.0;         // CdAx
  double addedMassAxial = 0.0;    // CaAx
};

struct MoorDynPoint {
  int id = 0;
  std::string attachment;  // Fixed, Coupled, Free, Vessel, Body<n>, ...
  Vec3 position_m = Vec3::Zero();  // MoorDyn's frame, z up
};

struct MoorDynLine {
  int id = 0;
  std::string type;
  int attachA = 0;  // point IDs; node 0 is end A
  int attachB = 0;
  double length_m = 0.0;
  int segments = 0;  // N: nodes 0..N
};

struct MoorDynInput {
  std::filesystem::path file;
  std::vector<MoorDynLineType> lineTypes;
  std::vector<MoorDynPoint> points;
  std::vector<MoorDynLine> lines;
  double depth_m = 0.0;  // WtrDpth (required)
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.80665;
  bool steadyCurrents = false;  // Currents 1: current_profile.txt beside the input
  // The seabed on each node's contact area d l (MoorDyn's defaults when not given).
  double seabedStiffness_Pa_m = 3.0e6;    // kBot
  double seabedDamping_Pa_s_m = 3.0e5;    // cBot

  const MoorDynLineType& lineType(const std::string& name) const;  // throws std::out_of_range
  const MoorDynPoint& point(int id) const;
  const MoorDynLine* line(int id) const;  // nullptr if none
};

MoorDynInput readMoorDynInput(const std::filesystem::path& path);

// One row of MoorDyn's steady current profile: depth below the surface (positive down)
// and the horizontal velocity.
struct MoorDynCurrentRow {
  double depth_m = 0.0;
  double ux_m_s = 0.0;
  double uy_m_s = 0.0;
};
// current_profile.txt: three header lines, then "z ux [uy [uz]]" per line (z up).
std::vector<MoorDynCurrentRow> readMoorDynCurrentProfile(const std::filesystem::path& path);

}  // namespace buoysim
