# The paper's buoy and line (scenes/paper.yaml) in a measured sea: a surface-elevation
# record at a point (scenes/data/wave_rider.csv, 512 s at 2 Hz) turned into components by
# FFT, long-crested towards +X. The record repeats after its 512 s. Keys: scenes/README.md.
name: record
description: >-
  The Driscoll & Nahon (1996) navigation buoy in the sea of a wave-rider record
  (H_s about 1.5 m, T_p about 8 s) in a 0.30 m/s current.

water:
  depth_m: 60              # tidal channel of the field trials
  density_kg_m3: 1025
  gravity_m_s2: 9.81

waves:
  type: record
  file: data/wave_rider.csv  # time,elevation in s,m; relative to this file
  direction_deg: 0
  kinematics: wheeler
  ramp_s: 20

current:
  speed_m_s: 0.30          # uniform, +X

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
  title: "Navigation buoy in a recorded sea"

camera:
  preset: perspective
  azimuth_deg: -60
  elevation_deg: 15
  distance_m: 0            # frame the whole system
  fov_deg: 40
  auto_target: true
