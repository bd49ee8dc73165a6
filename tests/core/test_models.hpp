// Model definitions for the core tests, built in code (the core knows no YAML).
#pragma once

#include <cmath>

#include "core/model/model_def.hpp"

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

// scenes/fairlead_airy.yaml in code: a 70 m slightly buoyant linear line (EA 2e5 N, d 0.02 m,
// 0.3 kg/m, Morison C_dn 1.2, C_dt 0.008, C_an 1, C_at 0, damping critical for one element)
// from the anchor in 60 m to a top at (34, 0, 0) riding the surface particle of an H 1 m, T 10 s
// wave, in a uniform 0.5 m/s current, no wave kinematics on the line.
inline ModelDef fairleadModelDef(int elements = 40) {
  ModelDef def;
  def.waves.type = WaveType::Airy;
  def.waves.height_m = 1.0;
  def.waves.period_s = 10.0;
  def.waves.on_line = false;
  def.current.speed_m_s = 0.5;
  def.top.type = TopType::Prescribed;
  def.top.motion = TopMotionType::AiryParticle;
  def.top.mean_x_m = 34.0;
  SegmentDef rope;
  rope.name = "rope";
  rope.law = TensionLaw::Linear;
  rope.length_m = 70.0;
  rope.diameter_m = 0.02;
  rope.mass_per_length_kg_m = 0.3;
  rope.specific_gravity = 0.3 / (1025.0 * 3.141592653589793 / 4.0 * 0.02 * 0.02);
  rope.axial_stiffness_N = 2.0e5;
  rope.drag_model = DragModel::Morison;
  rope.drag_normal = 1.2;
  rope.drag_axial = 0.008;
  rope.added_mass_normal = 1.0;
  rope.added_mass_axial = 0.0;
  rope.damping_Ns = 70.0 / elements * std::sqrt(2.0e5 * 0.3);  // l_e sqrt(EA m): MoorDyn's BA = -1
  def.line.elements = elements;
  def.line.segments = {rope};
  return def;
}

// scenes/snap_chain.yaml in code: a 66 m studless chain (0.327 kg/m, volume-equivalent d
// 7.31 mm, SG 7.8, EA 8e4 N, no internal damping, Morison C_dn 1.5, C_dt 0.096, C_an 3.8,
// C_at 0) in 6 m of fresh water on a bed of 1.778e9 Pa/m (1.3e7 N/m per metre of chain),
// critically damped, friction 0.3 with v_c 0.01 m/s; its top at (65.1, 0, -0.6) driven on a
// vertical circle of radius 0.4 m at 2.5 s, ramped in over three periods.
inline ModelDef snapChainModelDef(int elements = 165) {
  ModelDef def;
  def.water.depth_m = 6.0;
  def.water.density_kg_m3 = 1000.0;
  def.waves.type = WaveType::None;
  def.waves.height_m = 0.0;
  def.current.speed_m_s = 0.0;
  def.seabed.stiffness_Pa_m = 1.778e9;
  def.seabed.damping_ratio = 1.0;
  def.seabed.friction = 0.3;
  def.seabed.friction_velocity_m_s = 0.01;
  def.top.type = TopType::Prescribed;
  def.top.motion = TopMotionType::Sinusoid;
  def.top.mean_x_m = 65.1;
  def.top.mean_z_m = -0.6;
  def.top.x = {0.4, 2.5, 90.0};  // R cos(w t)
  def.top.z = {0.4, 2.5, 0.0};   // R sin(w t), Z down
  def.top.ramp_s = 7.5;
  SegmentDef chain;
  chain.name = "chain";
  chain.law = TensionLaw::Linear;
  chain.length_m = 66.0;
  chain.diameter_m = 0.00731;
  chain.mass_per_length_kg_m = 0.327;
  chain.specific_gravity = 7.8;
  chain.axial_stiffness_N = 8.0e4;
  chain.drag_model = DragModel::Morison;
  chain.drag_normal = 1.5;
  chain.drag_axial = 0.096;
  chain.added_mass_normal = 3.8;
  chain.added_mass_axial = 0.0;
  chain.damping_Ns = 0.0;
  def.line.elements = elements;
  def.line.segments = {chain};
  return def;
}

}  // namespace buoysim::testing
