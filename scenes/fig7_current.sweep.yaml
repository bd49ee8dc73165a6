# Driscoll & Nahon (1996), Fig. 7 and Table 2 cases 1-5: tension at the buoy against
# current at H = 1 m (the paper's Table 2 has no 2.5 m/s case; Fig. 7 spans 0.5-3 m/s).
name: fig7_current
description: Top tension statistics for currents 0.5-3 m/s, wave height 1 m, period 10 s.
scene: paper.yaml
set:
  waves.height_m: 1.0
vary:
  current.speed_m_s: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
