# The paper's buoy and line (scenes/paper.yaml) in a storm: a short-crested JONSWAP sea,
# H_s 3 m, T_p 9 s, gamma 3.3, cos^{2s} spreading with s = 8, for 30 minutes. Keys:
# scenes/README.md; the sea: MODEL.md "Irregular seas".
name: storm
description: >-
  The Driscoll & Nahon (1996) navigation buoy in a short-crested JONSWAP sea: H_s 3 m,
  T_p 9 s, gamma 3.3, spreading s = 8, 200 components, seed 1, in a 0.30 m/s current.

water:
  depth_m: 60              # tidal channel of the field trials
  density_kg_m3: 1025
  gravity_m_s2: 9.81

waves:
  type: jonswap
  height_m: 3.0            # H_s = 4 sqrt(m0)
  period_s: 9              # T_p
  peak_enhancement: 3.3    # gamma
  direction_deg: 0         # mean direction, towards +X
  spreading: 8             # short-crested
  components: 200
  seed: 1
  kinematics: wheeler
  kinematics_grid: true    # interpolated from knots near the nodes: 2x faster here (scenes/README.md)
  ramp_s: 20

current:
  speed_m_s: 0.30          # uniform, +X

seabed:                    # per unit contact area (d x the node's share of line): mesh independent
  stiffness_Pa_m: 3.0e6    # MoorDyn's default kBot, a firm sandy bed; 2.2e5 N/m on a 2 m node of 36 mm rope
  damping_ratio: 1.0       # OrcaFlex's default seabed damping: 100 % of each node's critical damping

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

analysis:
  storm_duration_s: 10800  # the most probable maximum of a 3-hour storm

simulation:
  duration_s: 1800
  output_dt_s: 0.1
  analysis_start_s: 100    # statistics over 100-1800 s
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
  title: "Navigation buoy in a storm (JONSWAP)"

camera:
  preset: perspective
  azimuth_deg: -60
  elevation_deg: 15
  distance_m: 0            # frame the whole system
  fov_deg: 40
  auto_target: true
