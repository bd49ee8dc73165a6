name: malformed
scene: ../../../../scenes/paper.yaml
set: {simulation.duration_s: 60, simulation.analysis_start_s: 10
parameters:
  - {key: buoy.mass_kg, bounds: [150, 600]}
cases:
  - name: calm
    targets:
      - {output: top_tension, statistic: mean, value: 100}
