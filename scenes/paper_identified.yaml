# Identified by `buoysim fit scenes/paper.fit.yaml` (fit 'paper_fit'): the scene scenes/paper.yaml with the values below written in.
# Objective (weighted RMS of ln(ours / target) over 30 targets in 11 cases): 0.5208 before, 0.1181 after; report: fit_report.md.
#   line.segments[0].length_m = 140
#   line.segments[0].diameter_m = 0.0200968
#   line.segments[0].mass_per_length_kg_m = 0.186982
#   line.segments[0].drag_normal = 1
#   buoy.drag_x = 1.5
#   buoy.diameter_m = 0.710542
#   buoy.mass_kg = 1500
#   buoy.height_m = 8
#
# The paper's system (Driscoll & Nahon 1996) with the project's choices for what the
# paper does not give (MODEL.md, parameter table). Keys: scenes/README.md.
name: paper_identified
description: >-
  Driscoll & Nahon (1996): a spar buoy on 80 m of floating synthetic rope in 60 m of
  water, a 54 kg clump 22 m below the buoy; H 1 m, T 10 s waves in a 0.30 m/s current.

water:
  depth_m: 60              # tidal channel of the field trials
  density_kg_m3: 1025
  gravity_m_s2: 9.81

waves:
  type: airy
  height_m: 1.0            # crest to trough
  period_s: 10
  ramp_s: 20               # amplitude ramped in over the first two periods

current:
  speed_m_s: 0.30          # uniform, +X

seabed:
  stiffness_N_m: 1.0e5

buoy:                      # small spar navigation buoy
  mass_kg: 1500
  diameter_m: 0.710542
  height_m: 8
  drag_x: 1.5
  drag_z: 1.2
  added_mass_kg: 0         # the paper has none
  mast_height_m: 1.5

line:
  elements: 40
  segments:                # from the buoy down to the anchor
    - name: rope
      type: synthetic
      length_m: 140         # scope 1.33
      diameter_m: 0.0200968
      mass_per_length_kg_m: 0.186982
      specific_gravity: 0.89   # floats
      breaking_strength_N: 1.0e5
      drag_normal: 1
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
  title: "Driscoll & Nahon (1996): moored navigation buoy"

camera:
  preset: perspective
  azimuth_deg: 45          # from the buoy's side, down the line towards the sun
  elevation_deg: 22
  distance_m: 0            # frame the whole system
  fov_deg: 55
  auto_target: true
