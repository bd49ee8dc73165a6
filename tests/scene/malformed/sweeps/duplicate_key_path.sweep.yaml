name: malformed
scene: ../../../../scenes/paper.yaml
vary:
  current.speed_m_s: [0.5, 1.0]
  current.speed_m_s: [1.5]
