# The paper's unknowns identified from its own results: the 30 legible values of
# Driscoll & Nahon (1996), Tables 1 and 2 (src/app/paper_reference.cpp), tension at the buoy
# in lbf over t = 100-600 s. Weights: every mean, max and min 1, every standard deviation
# 1/2, except that the two standard deviations the paper prints for H 1 m, U 1 m/s (113 and
# 173 lbf, Table 2 cases 2 and 7) conflict: they count once, as their geometric mean 140 lbf,
# with weight 1/4 (and the minimum both cases give, 466 lbf, once). On this objective the
# guesses of scenes/paper.yaml score 0.52. Keys: scenes/FIT.md.
#   buoysim fit scenes/paper.fit.yaml
name: paper_fit
description: Rope length and diameter, rope and buoy drag, buoy size and mass from Tables 1-2.
scene: paper.yaml
fitted_name: paper_identified

parameters:
  # The rope must reach the 60 m seabed with some scope; the paper's Fig. 6 shows it slack
  # in weak current, lying on the seabed near the anchor: 1.05-2.3 times the depth.
  - key: line.segments[0].length_m
    bounds: [63, 140]
  # Fibre mooring rope of a small navigation buoy: 20-60 mm. Its mass per length follows
  # the cross-section (d^2) from 0.60 kg/m at 36 mm; the breaking strength stays 100 kN,
  # which keeps the strains inside the virgin curve's range (MODEL.md).
  - key: line.segments[0].diameter_m
    bounds: [0.020, 0.060]
    log: true
    scales:
      line.segments[0].mass_per_length_kg_m: 2
  # Normal drag of stranded rope: 1.0-2.0 (smooth cylinder 1.0-1.2, stranded and fouled higher).
  - key: line.segments[0].drag_normal
    bounds: [1.0, 2.0]
  # A cylinder in cross-flow at Re 1e5-1e6: 0.5-1.2; up to 1.5 with fenders and chains.
  - {key: buoy.drag_x, bounds: [0.5, 1.5]}
  # Small spar and can buoys: hull 0.5-1.6 m across, 2-8 m tall, 150-1500 kg with ballast.
  - {key: buoy.diameter_m, bounds: [0.5, 1.6]}
  - {key: buoy.mass_kg, bounds: [150, 1500], log: true}
  - {key: buoy.height_m, bounds: [2.0, 8.0]}

cases:
  # Table 1: simulation columns (mean, max, min, std).
  - name: t1_h2_u030
    set: {waves.height_m: 2.0, current.speed_m_s: 0.30}
    targets:
      - {output: top_tension, statistic: mean, value: 152, unit: lbf, weight: 1}
      - {output: top_tension, statistic: max, value: 173, unit: lbf, weight: 1}
      - {output: top_tension, statistic: min, value: 141, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 11, unit: lbf, weight: 0.5}
  - name: t1_h1_u030
    set: {waves.height_m: 1.0, current.speed_m_s: 0.30}
    targets:
      - {output: top_tension, statistic: mean, value: 136, unit: lbf, weight: 1}
      - {output: top_tension, statistic: max, value: 139, unit: lbf, weight: 1}
      - {output: top_tension, statistic: min, value: 133, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 2, unit: lbf, weight: 0.5}
  - name: t1_h1_u015
    set: {waves.height_m: 1.0, current.speed_m_s: 0.15}
    targets:
      - {output: top_tension, statistic: mean, value: 108, unit: lbf, weight: 1}
      - {output: top_tension, statistic: max, value: 110, unit: lbf, weight: 1}
      - {output: top_tension, statistic: min, value: 105, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 2, unit: lbf, weight: 0.5}
  # Table 2, cases 1-5: current at H = 1 m (case 2 is also case 7).
  - name: t2_h1_u050
    set: {waves.height_m: 1.0, current.speed_m_s: 0.5}
    targets:
      - {output: top_tension, statistic: min, value: 191, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 27, unit: lbf, weight: 0.5}
  - name: t2_h1_u100
    set: {waves.height_m: 1.0, current.speed_m_s: 1.0}
    targets:
      - {output: top_tension, statistic: min, value: 466, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 140, unit: lbf, weight: 0.25}  # sqrt(113 x 173)
  - name: t2_h1_u150
    set: {waves.height_m: 1.0, current.speed_m_s: 1.5}
    targets:
      - {output: top_tension, statistic: min, value: 1178, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 235, unit: lbf, weight: 0.5}
  - name: t2_h1_u200
    set: {waves.height_m: 1.0, current.speed_m_s: 2.0}
    targets:
      - {output: top_tension, statistic: min, value: 2372, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 257, unit: lbf, weight: 0.5}
  - name: t2_h1_u300
    set: {waves.height_m: 1.0, current.speed_m_s: 3.0}
    targets:
      - {output: top_tension, statistic: min, value: 6513, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 263, unit: lbf, weight: 0.5}
  # Table 2, cases 6, 8 and 9: wave height at U = 1 m/s.
  - name: t2_h05_u100
    set: {waves.height_m: 0.5, current.speed_m_s: 1.0}
    targets:
      - {output: top_tension, statistic: max, value: 815, unit: lbf, weight: 1}
      - {output: top_tension, statistic: min, value: 565, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 89, unit: lbf, weight: 0.5}
  - name: t2_h2_u100
    set: {waves.height_m: 2.0, current.speed_m_s: 1.0}
    targets:
      - {output: top_tension, statistic: max, value: 1225, unit: lbf, weight: 1}
      - {output: top_tension, statistic: min, value: 328, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 320, unit: lbf, weight: 0.5}
  - name: t2_h3_u100
    set: {waves.height_m: 3.0, current.speed_m_s: 1.0}
    targets:
      - {output: top_tension, statistic: min, value: 213, unit: lbf, weight: 1}
      - {output: top_tension, statistic: std, value: 441, unit: lbf, weight: 0.5}

constraints:
  # A navigation buoy must stay afloat with its light above water: at least 10 % of the
  # hull dry in the strongest current the paper simulates.
  - {case: t2_h1_u300, output: buoy_draft_fraction, statistic: max, at_most: 0.9}

search:
  seed: 1
  # The global stage on cheap runs: 300 s (statistics over 100-300 s, 20 periods of the
  # steady state), 20 elements, tolerances 1e-4; a fifth of the cost of a full evaluation,
  # and the present guesses score 0.5245 there against 0.5208 on the full runs. The local
  # stage then refines on the full cases (600 s, 40 elements, the scene's tolerances).
  global:
    algorithm: crs2
    evaluations: 200
    set: {simulation.duration_s: 300, line.elements: 20, simulation.integrator.rtol: 1.0e-4,
          simulation.integrator.atol: 1.0e-4}
  local: {algorithm: cobyla, evaluations: 80, relative_tolerance: 1.0e-3, initial_step: 0.05}

sensitivity: {relative_step: 0.02}
