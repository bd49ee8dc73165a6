# A slack chain snatched taut (issues 22 and 25): a model-basin test of a studless chain in
# 6 m of fresh water, its top driven on a vertical circle of radius 0.4 m at 2.5 s in the
# plane of the line. Most of the chain lies on the bed; at every cycle the hanging part lifts,
# goes slack and snatches taut, which is where a chain mooring's design load comes from.
#
# Chain: 66 m, 0.327 kg/m in air, steel 7800 kg/m^3: the volume-equivalent diameter
# sqrt(4 x 0.327 / (pi 7800)) = 7.31 mm and specific gravity 7.8 (fresh water 1000 kg/m^3).
# EA 8.0e4 N, tension only, no internal damping. Morison on that diameter: C_dn 1.5,
# C_dt 0.096 on pi d, C_an 3.8, C_at 0 (the basin's identified values).
#
# Seabed: the basin's stiffness, 1.3e7 N/m per metre of chain, given per unit contact area so
# that it does not change with the element count: k = 1.3e7 / d = 1.3e7 / 0.00731 =
# 1.778e9 Pa/m (a node of length l on the bed gets K = k d l, MoorDyn's kBot on d l). Contact
# damping at the critical ratio (OrcaFlex's default seabed damping, 100 %) stops a landing
# link ringing on that stiff spring; friction 0.3 with v_c 0.01 m/s.
#
# Top: mean position 65.1 m from the anchor, 0.6 m above still water (Z = -0.6 m, Z down),
# moving x = x0 + R cos(w t), z = z0 + R sin(w t) (a sinusoid of phase 90 deg along X and 0 deg
# along Z), ramped in over three periods; 12 periods in all, statistics over the last five.
name: snap_chain
description: 66 m studless chain in 6 m of fresh water, its top driven on a 0.4 m vertical circle at 2.5 s; the hanging part goes slack and snatches taut every cycle.

water:   {depth_m: 6.0, density_kg_m3: 1000, gravity_m_s2: 9.81}
waves:   {type: none}
current: {speed_m_s: 0.0}
seabed:
  stiffness_Pa_m: 1.778e9        # 1.3e7 N/m per metre of chain on d = 7.31 mm
  damping_ratio: 1.0             # of each node's critical damping on its spring
  friction: 0.3
  friction_velocity_m_s: 0.01

top:
  type: prescribed
  motion: sinusoid
  mean_x_m: 65.1
  mean_y_m: 0
  mean_z_m: -0.6                 # 0.6 m above still water
  x: {amplitude_m: 0.4, period_s: 2.5, phase_deg: 90}   # R cos(w t)
  z: {amplitude_m: 0.4, period_s: 2.5, phase_deg: 0}    # R sin(w t), Z down
  ramp_s: 7.5                    # three periods

line:
  elements: 165                  # 0.4 m
  segments:
    - name: chain
      type: chain                # linear, tension only (eq. 3)
      length_m: 66
      diameter_m: 0.00731        # volume-equivalent
      mass_per_length_kg_m: 0.327
      specific_gravity: 7.8
      axial_stiffness_N: 8.0e4
      drag_model: morison
      drag_normal: 1.5           # C_dn on d
      drag_axial: 0.096          # C_dt on pi d
      added_mass_normal: 3.8
      added_mass_axial: 0.0
      damping_Ns: 0              # no internal damping

simulation:
  duration_s: 30                 # 12 periods
  output_dt_s: 0.01
  analysis_start_s: 17.5         # the last five periods
  # 1e-4 keeps the mean cycle maximum within 0.05 % of runs at 1e-6 and 1e-7, at 40 and 165
  # elements, for a quarter to a thirteenth of their steps; 3e-4 is 1 % off (bench/snap_loads.md).
  integrator: {method: bdf2, rtol: 1.0e-4, atol: 1.0e-4}

video:  {start_s: 17.5, duration_s: 12.5, fps: 30, width: 1280, height: 720, tension_max_N: 600}  # the snatches reach ~520 N
camera: {preset: side}
