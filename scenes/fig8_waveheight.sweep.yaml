# Driscoll & Nahon (1996), Fig. 8 and Table 2 cases 6-9: tension at the buoy against wave
# height at U = 1 m/s.
name: fig8_waveheight
description: Top tension statistics for wave heights 0.5-3 m, current 1 m/s, period 10 s.
scene: paper.yaml
set:
  current.speed_m_s: 1.0
vary:
  waves.height_m: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
