# A line driven from its top (issue 13): the system of the MoorDyn v2.7.1 sample in
# tests/data/moordyn/. A 70 m slightly buoyant linear line (EA 2e5 N; volume-equivalent
# diameter 0.02 m; 0.3 kg/m, displacing 0.322 kg/m of sea water: net weight -0.216 N/m)
# from the anchor in 60 m of water to a fairlead at (34, 0, 0) that rides the surface water
# particle of an H 1 m, T 10 s Airy wave (a small buoy following the water), in a uniform
# 0.5 m/s current. The line sees no wave kinematics (MoorDyn's WaveKin 0): only the current
# and the fairlead's motion. Morison drag C_dn 1.2 (on d), C_dt 0.008 (on pi d), added mass
# C_an 1.0, C_at 0; internal damping critical for one element as MoorDyn defines it
# (BA = -1): C_D = l_e sqrt(EA m) = 1.75 m x sqrt(2e5 N x 0.3 kg/m) = 428.7 N s, acting at every
# strain as MoorDyn's does (damping_acts: always; scenes/README.md says what it changes).
name: fairlead_airy
description: 70 m buoyant line from a 60 m deep anchor to a fairlead riding the Airy particle path of an H 1 m, T 10 s wave, 0.5 m/s current.

water:   {depth_m: 60, density_kg_m3: 1025, gravity_m_s2: 9.81}
waves:   {type: airy, height_m: 1.0, period_s: 10, ramp_s: 20, on_line: false}
current: {speed_m_s: 0.5}
seabed:  {stiffness_N_m: 1.0e5}

top:
  type: prescribed
  motion: airy_particle      # the water particle whose mean position is the fairlead's
  mean_x_m: 34
  mean_y_m: 0
  mean_z_m: 0

line:
  elements: 40
  segments:
    - name: rope
      type: wire               # linear: T = EA strain (eq. 3)
      length_m: 70
      diameter_m: 0.02
      mass_per_length_kg_m: 0.3
      specific_gravity: 0.9316386912696312   # 0.3 kg/m over the 0.322013 kg/m it displaces
      axial_stiffness_N: 2.0e5
      drag_model: morison
      drag_normal: 1.2         # C_dn on the projected area d per unit length
      drag_axial: 0.008        # C_dt on the surface area pi d per unit length
      added_mass_normal: 1.0
      added_mass_axial: 0.0
      damping_Ns: 428.66       # l_e sqrt(EA m), l_e = 70 / 40 m
      damping_acts: always     # slack or taut, as in MoorDyn (the paper's: while_taut)

simulation:
  duration_s: 600
  output_dt_s: 0.1
  analysis_start_s: 100
  # 7e-5 keeps the top-tension statistics within 0.04 % of a 100x tighter run (bench_simulation);
  # the snatch at every trough sets the step, not the default tolerance's 7e-6.
  integrator: {method: bdf2, rtol: 7.0e-5, atol: 7.0e-5}

video:  {start_s: 100, duration_s: 30, fps: 30, width: 1280, height: 720, tension_max_N: 1000}
camera: {preset: side}
