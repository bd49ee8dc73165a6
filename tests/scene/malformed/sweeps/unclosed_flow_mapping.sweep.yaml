name: malformed
scene: ../../../../scenes/paper.yaml
set: {simulation.duration_s: 60, simulation.analysis_start_s: 10
vary:
  current.speed_m_s: [0.5, 1.0]
