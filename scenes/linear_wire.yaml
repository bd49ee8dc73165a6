# A catenary test case: one linear (EA) wire, no clump, no waves. A wire in still water
# would hang straight down with its excess lying on the seabed: nothing pulls sideways.
# Here a 1 m/s current acts on the buoy only (the wire has drag_normal 0), so the wire
# carries nothing but its own weight and a constant horizontal tension: an exact elastic
# catenary. Expected (statics, continuous wire): draft 0.455 m, horizontal tension
# 280 N, tension 708 N at the buoy (66.7 deg from horizontal) and 285 N at the anchor
# (10.5 deg), buoy 45.7 m downstream. (The top element's mean tension is 701 N.)
name: linear_wire
description: Elastic catenary of a 70 m steel wire (EA 5e6 N) in 50 m of water, pulled sideways by the buoy's drag.

water:   {depth_m: 50, density_kg_m3: 1025, gravity_m_s2: 9.81}
waves:   {type: none}
current: {speed_m_s: 1.0}
seabed:  {stiffness_N_m: 1.0e5}
buoy:    {mass_kg: 300, diameter_m: 1.0, height_m: 4.0, drag_x: 1.2, drag_z: 1.2}

line:
  elements: 40
  segments:
    - name: wire
      type: wire
      length_m: 70
      diameter_m: 0.01
      mass_per_length_kg_m: 1.0
      specific_gravity: 7.8        # steel
      axial_stiffness_N: 5.0e6     # EA
      drag_normal: 0               # weight only: the analytic catenary
      added_mass: 1.0
      damping_Ns: 0

simulation:
  duration_s: 120
  output_dt_s: 0.1
  analysis_start_s: 20
  integrator: {method: dopri5, rtol: 1.0e-8, atol: 1.0e-8}

video:  {start_s: 0, duration_s: 20, fps: 30, width: 1280, height: 720}
camera: {preset: side}
