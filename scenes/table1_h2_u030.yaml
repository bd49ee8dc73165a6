# Driscoll & Nahon (1996), Table 1: H 2.0 m, U 0.30 m/s. The system of paper.yaml.
# Paper, tension at the buoy in lbf (sim / field): mean 152/150, max 173/200, min 141/110, std 11/14.
name: table1_h2_u030
description: Table 1 case, wave height 2.0 m and current 0.30 m/s; statistics over 100-600 s.

water:      {depth_m: 60, density_kg_m3: 1025, gravity_m_s2: 9.81}
waves:      {type: airy, height_m: 2.0, period_s: 10, ramp_s: 20}
current:    {speed_m_s: 0.30}
seabed:     {stiffness_N_m: 1.0e5}
buoy:       {mass_kg: 300, diameter_m: 1.0, height_m: 4.0, drag_x: 1.2, drag_z: 1.2,
             added_mass_kg: 0, mast_height_m: 1.5}

line:
  elements: 40
  segments:
    - {name: rope, type: synthetic, length_m: 80, diameter_m: 0.036, mass_per_length_kg_m: 0.60,
       specific_gravity: 0.89, breaking_strength_N: 1.0e5, drag_normal: 1.5, added_mass: 1.0,
       damping_Ns: 1000}
  clumps:
    - {at_m: 22, mass_kg: 54, specific_gravity: 7.66, drag: 1.0, area_m2: 0.03}

simulation:
  duration_s: 600
  output_dt_s: 0.1           # 10 Hz samples
  analysis_start_s: 100
  integrator: {method: bdf2, rtol: 7.0e-6, atol: 7.0e-6}
