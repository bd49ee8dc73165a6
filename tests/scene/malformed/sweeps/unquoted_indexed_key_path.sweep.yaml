name: malformed
scene: ../../../../scenes/paper.yaml
set: {line.segments[0].length_m: 85}
vary:
  current.speed_m_s: [0.5, 1.0]
