# A navigation buoy on a chain to a concrete sinker, in a storm that drags the sinker for part
# of the run (issue 25). Every number below is chosen, not measured; the sources:
#
# Buoy: a 2.0 m IALA-style float of 1.2 t (the point buoy of the paper, scaled): free draft
#   1200 / (1025 pi 1.0^2) = 0.37 m, 2.5 m high.
# Chain: 22 mm studless, 10.6 kg/m in air (0.0219 d^2 kg/m, d in mm), EA 4.1e7 N
#   (0.854e8 d^2 N, d in m: the studless rule OrcaFlex's line wizard and MoorPy use), 60 m in
#   20 m of water (scope 3). Hydrodynamics on the volume-equivalent diameter
#   sqrt(4 x 10.6 / (pi 7850)) = 41.5 mm: C_dn 1.333, C_dt 0.639 (on pi d), C_an 1.0, C_at 0.5
#   (MoorPy's studless-chain coefficients). Internal damping 10 % of critical per element.
# Sinker: a 1.6 x 1.6 x 0.5 m block of concrete (2400 kg/m^3): 3.07 t, specific gravity 2.34 in
#   sea water, submerged weight 17.2 kN; friction 0.6 on sand (concrete on sand, 0.5-0.7, as
#   IALA's guideline on the mooring of floating aids gives); base 2.56 m^2 on the bed; frontal
#   area 0.8 m^2 with C_d 1.2 against the current near the bed.
# Seabed: MoorDyn's default kBot 3e6 Pa/m (firm sand) on each node's contact area d x l, 100 % of
#   critical damping (OrcaFlex's default), friction 0.6 on the chain as on the sinker.
# Sea: a short-crested JONSWAP storm, H_s 4.5 m, T_p 9 s, gamma 3.3, spreading s = 8, with a
#   1.2 m/s tidal current at 30 deg to the waves: steep breaking seas in a harbour approach.
name: sinker_storm
description: >-
  A 1.2 t navigation buoy on 60 m of 22 mm chain to a 3 t concrete sinker in 20 m of water, in a
  JONSWAP storm (H_s 4.5 m, T_p 9 s) with a 1.2 m/s current at 30 deg; the sinker drags at the
  largest snatches.

water: {depth_m: 20, density_kg_m3: 1025, gravity_m_s2: 9.81}

waves:
  type: jonswap
  height_m: 4.5              # H_s
  period_s: 9                # T_p
  peak_enhancement: 3.3
  direction_deg: 0
  spreading: 8
  components: 200
  seed: 1
  kinematics: wheeler
  kinematics_grid: true
  ramp_s: 30

current: {speed_m_s: 1.2, direction_deg: 30}

seabed:
  stiffness_Pa_m: 3.0e6      # MoorDyn's default kBot
  damping_ratio: 1.0         # OrcaFlex's default: 100 % of critical
  friction: 0.6
  friction_velocity_m_s: 0.01

anchor:
  type: sinker
  mass_kg: 3072              # 1.6 x 1.6 x 0.5 m of concrete at 2400 kg/m^3
  specific_gravity: 2.34     # 2400 / 1025
  friction: 0.6              # concrete on sand
  footprint_m2: 2.56
  area_m2: 0.8               # frontal
  drag: 1.2

buoy:
  mass_kg: 1200
  diameter_m: 2.0
  height_m: 2.5
  drag_x: 1.0
  drag_z: 1.2
  added_mass_kg: 0
  mast_height_m: 2.5

line:
  elements: 30
  segments:
    - name: chain
      type: chain
      length_m: 60
      diameter_m: 0.0415       # volume-equivalent
      mass_per_length_kg_m: 10.6
      specific_gravity: 7.66   # 7850 / 1025
      axial_stiffness_N: 4.1e7
      drag_model: morison
      drag_normal: 1.333
      drag_axial: 0.639
      added_mass_normal: 1.0
      added_mass_axial: 0.5
      damping_Ns: 4170         # 0.1 x l_e sqrt(EA m), l_e = 2 m

analysis:
  storm_duration_s: 10800

simulation:
  duration_s: 600
  output_dt_s: 0.1
  analysis_start_s: 60
  integrator: {method: bdf2, rtol: 1.0e-5, atol: 1.0e-5, max_step_s: 0.5}

video:
  start_s: 120
  duration_s: 60
  fps: 30
  width: 1280
  height: 720
  title: "Navigation buoy on a sinker in a storm"
  tension_max_N: 12000       # the colour scale: the snatches reach ~10.5 kN at the sinker

camera: {preset: perspective, azimuth_deg: -60, elevation_deg: 12, distance_m: 0, fov_deg: 40, auto_target: true}
