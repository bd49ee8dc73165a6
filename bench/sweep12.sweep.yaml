# The 12-run sweep of bench/bench_sweep.sh: 3 currents x 4 wave heights on the paper's
# system, 1200 s each, for the parallel speed-up of `buoysim sweep` (2 threads against 1).
name: bench_sweep12
description: Parallel speed-up benchmark, 3 currents x 4 wave heights.
scene: ../scenes/paper.yaml
set:
  simulation.duration_s: 1200
vary:
  current.speed_m_s: [0.5, 1.0, 1.5]
  waves.height_m: [0.5, 1.0, 2.0, 3.0]
