# An ensemble of the storm (scenes/storm.yaml): five seeds of the same JONSWAP sea. Besides
# sweep.csv the sweep writes ensemble.json and ensemble.md: each seed's maximum top tension,
# their Gumbel fit (moments), its most probable maximum and 90 % value.
name: storm_seeds
description: The storm scene's top tension over five seeds of its sea.
scene: storm.yaml
vary:
  waves.seed: [1, 2, 3, 4, 5]
