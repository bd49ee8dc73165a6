# The paper's system in a tidal channel where waves and current cross: the waves travel
# towards 0 deg (+X, north), the tidal current flows towards 60 deg with a 1/7 power-law
# profile. The buoy drifts off the waves' line and swings round its anchor in 3-D.
# Keys: scenes/README.md.
name: crossing
description: >-
  The paper's buoy and rope (Driscoll & Nahon 1996) with H 1 m, T 10 s waves towards
  0 deg and a 0.5 m/s tidal current (at the surface, 1/7 power law) towards 60 deg.

water:
  depth_m: 60              # tidal channel of the field trials
  density_kg_m3: 1025
  gravity_m_s2: 9.81

waves:
  type: airy
  height_m: 1.0            # crest to trough
  period_s: 10
  ramp_s: 20               # amplitude ramped in over the first two periods
  direction_deg: 0         # travelling towards +X (north)

current:
  profile: power           # U(Z) = U_s ((h - Z) / h)^(1/p)
  speed_m_s: 0.5           # at the surface
  power_exponent: 7        # tidal channels
  direction_deg: 60        # flowing towards 60 deg, from +X towards +Y

seabed:
  stiffness_N_m: 1.0e5

buoy:                      # small spar navigation buoy
  mass_kg: 300
  diameter_m: 1.0
  height_m: 4.0
  drag_x: 1.2
  drag_z: 1.2
  added_mass_kg: 0         # the paper has none
  mast_height_m: 1.5

line:
  elements: 40
  segments:                # from the buoy down to the anchor
    - name: rope
      type: synthetic
      length_m: 80         # scope 1.33
      diameter_m: 0.036
      mass_per_length_kg_m: 0.60
      specific_gravity: 0.89   # floats
      breaking_strength_N: 1.0e5
      drag_normal: 1.5
      added_mass: 1.0
      damping_Ns: 1000     # about 0.2 of critical per element
  clumps:
    - {at_m: 22, mass_kg: 54, specific_gravity: 7.66, drag: 1.0, area_m2: 0.03}

simulation:
  duration_s: 600
  output_dt_s: 0.1
  analysis_start_s: 100    # statistics over 100-600 s
  element_tensions: false
  integrator:
    method: bdf2
    rtol: 7.0e-6
    atol: 7.0e-6
    max_step_s: 0.5
    min_step_s: 1.0e-9

video:
  start_s: 120
  duration_s: 60
  fps: 30
  width: 1280
  height: 720
  msaa: 4
  mp4: true
  png: false
  crf: 20
  preset: veryfast
  title: "Crossing sea: waves to 0 deg, tidal current to 60 deg"

camera:
  preset: perspective
  azimuth_deg: -60
  elevation_deg: 15
  distance_m: 0            # frame the whole system
  fov_deg: 40
  auto_target: true
