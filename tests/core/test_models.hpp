// Model definitions for the core tests, built in code (the core knows no YAML).
#pragma once

#include "core/model_def.hpp"

namespace buoysim::testing {

// The paper's system with MODEL.md's parameter table (H 1 m, T 10 s, U 0.3 m/s, 40 elements).
inline ModelDef paperModelDef(double current_m_s = 0.30, double waveHeight_m = 1.0) {
  ModelDef def;
  def.current.speed_m_s = current_m_s;
  def.waves.height_m = waveHeight_m;
  def.waves.type = waveHeight_m > 0.0 ? WaveType::Airy : WaveType::None;
  SegmentDef rope;  // the defaults are the paper's rope
  rope.name = "synthetic";
  def.line.segments = {rope};
  def.line.clumps = {ClumpDef{}};
  return def;
}

// A single linear wire hanging from the buoy in still water: no current, no waves.
inline ModelDef wireModelDef(int elements = 40) {
  ModelDef def;
  def.water.depth_m = 50.0;
  def.waves.type = WaveType::None;
  def.waves.height_m = 0.0;
  def.current.speed_m_s = 0.0;
  SegmentDef wire;
  wire.name = "wire";
  wire.law = TensionLaw::Linear;
  wire.length_m = 70.0;
  wire.diameter_m = 0.01;
  wire.mass_per_length_kg_m = 1.0;
  wire.specific_gravity = 7.8;
  wire.axial_stiffness_N = 5.0e6;
  wire.damping_Ns = 0.0;
  def.line.elements = elements;
  def.line.segments = {wire};
  return def;
}

}  // namespace buoysim::testing
