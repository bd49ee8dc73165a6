name: malformed
scene: ../../../../scenes/paper.yaml
set: {line.segments[0].length_m: 85}
parameters:
  - {key: buoy.mass_kg, bounds: [150, 600]}
cases:
  - name: calm
    targets:
      - {output: top_tension, statistic: mean, value: 100}
