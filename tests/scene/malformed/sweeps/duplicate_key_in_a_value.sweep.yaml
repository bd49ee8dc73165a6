name: malformed
scene: ../../../../scenes/paper.yaml
set:
  waves: {height_m: 1, period_s: 8, height_m: 2}
vary:
  current.speed_m_s: [0.5, 1.0]
