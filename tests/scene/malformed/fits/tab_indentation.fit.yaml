name: malformed
scene: ../../../../scenes/paper.yaml
parameters:
	- {key: buoy.mass_kg, bounds: [150, 600]}
cases:
  - name: calm
    targets:
      - {output: top_tension, statistic: mean, value: 100}
