# The paper's navigation buoy (Driscoll & Nahon 1996: 300 kg, 1.0 m x 4.0 m) laid at a harbour
# entrance on the usual mooring of such a buoy: 45 m of 16 mm studless chain (a scope of 3) to
# a 2 t concrete sinker, in 15 m of water. The scene of scenes/harbour_entrance.assess.yaml,
# whose conditions set its sea, current and wind; here a moderate sea on the flood tide.
#
# Chain, after OrcaFlex's line type wizard for studless chain (d the nominal 16 mm): mass
# 19.9 d^2 t/m = 5.09 kg/m, EA 0.854e8 d^2 kN = 2.19e7 N, volume-equivalent diameter 1.8 d;
# Morison coefficients on it as scenes/sinker_storm.yaml. Strength, grade U2 of IACS UR W18
# (anchor chain cables), d in mm: breaking 0.01373 d^2 (44 - 0.08 d) kN = 150 kN, proof
# 0.00981 d^2 (44 - 0.08 d) kN = 107 kN. Check these against the chain maker's certificate.
name: harbour_entrance
description: >-
  The Driscoll & Nahon (1996) buoy at a harbour entrance: 45 m of 16 mm studless chain to a 2 t
  concrete sinker in 15 m of water, in a JONSWAP sea with a tidal current.

water: {depth_m: 15, density_kg_m3: 1025, gravity_m_s2: 9.81}

waves:
  type: jonswap
  height_m: 1.0              # H_s
  period_s: 5.5              # T_p
  peak_enhancement: 3.3
  direction_deg: 60          # from the open sea into the entrance
  spreading: 8
  components: 100
  seed: 1
  kinematics: wheeler
  kinematics_grid: true
  ramp_s: 30

current: {speed_m_s: 0.8, direction_deg: 90}   # the flood tide, into the harbour

seabed:
  stiffness_Pa_m: 3.0e6      # MoorDyn's default kBot
  damping_ratio: 1.0         # OrcaFlex's default: 100 % of critical
  friction: 0.6
  friction_velocity_m_s: 0.01

anchor:
  type: sinker
  mass_kg: 2000              # 1.2 x 1.2 x 0.58 m of concrete at 2400 kg/m^3
  specific_gravity: 2.34     # 2400 / 1025
  friction: 0.6              # concrete on sand
  footprint_m2: 1.44
  area_m2: 0.7               # frontal
  drag: 1.2

buoy:                        # the paper's
  mass_kg: 300
  diameter_m: 1.0
  height_m: 4.0
  drag_x: 1.2
  drag_z: 1.2
  added_mass_kg: 0
  mast_height_m: 1.5

line:
  elements: 20
  segments:
    - name: chain
      type: chain
      length_m: 45
      diameter_m: 0.0288       # volume-equivalent, 1.8 d
      mass_per_length_kg_m: 5.09
      specific_gravity: 7.66   # 7850 / 1025
      axial_stiffness_N: 2.19e7
      breaking_strength_N: 1.50e5
      proof_load_N: 1.07e5
      tn_curve: studless_chain # API RP 2SK: N R^3 = 316
      drag_model: morison
      drag_normal: 1.333
      drag_axial: 0.639
      added_mass_normal: 1.0
      added_mass_axial: 0.5
      damping_Ns: 2000         # about 0.1 x l_e sqrt(EA m), l_e = 2.25 m

analysis:
  storm_duration_s: 10800    # a 3 h storm for the most probable maximum

simulation:
  duration_s: 900
  output_dt_s: 0.1
  analysis_start_s: 120
  integrator: {method: bdf2, rtol: 1.0e-5, atol: 1.0e-5, max_step_s: 0.5}

video:
  start_s: 300
  duration_s: 30
  fps: 30
  width: 1280
  height: 720
  title: "Navigation buoy at a harbour entrance"

camera: {preset: perspective, azimuth_deg: -60, elevation_deg: 12, distance_m: 0, fov_deg: 40, auto_target: true}
