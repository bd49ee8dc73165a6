# A small assessment of the worked example's scene for the tests of `buoysim assess`
# (tests/app/test_assess_command.cpp, tests/assessment/test_assess_report_browser.py): four
# runs of 60 s on 10 elements, two conditions and a storm of two seeds, every check of a point
# buoy on a sinker; the design storm's video 2 s of 480 x 270 at 12 frames a second.
name: tiny
scene: ../../../scenes/harbour_entrance.yaml
set: {simulation.duration_s: 60, simulation.analysis_start_s: 20, line.elements: 10, video.duration_s: 2,
      video.width: 480, video.height: 270, video.fps: 12, video.msaa: 0}
design_life_years: 20
conditions:
  - {name: calm, probability: 0.6, waves: {height_m: 0.5, period_s: 4}}
  - {name: rough, probability: 0.4, waves: {height_m: 1.5, period_s: 6}, current: {direction_deg: 270}}
design_storms:
  - {name: storm, return_period_years: 50, seeds: 2, waves: {height_m: 2.5, period_s: 7.5}}
checks:
  line_safety: {}
  sinker_holding: {}
  anchor_uplift: {}
  chain_on_seabed: {}
  reserve_buoyancy: {}
  watch_circle: {allowed_radius_m: 42}
  fatigue: {}
