# Driscoll & Nahon (1996), Fig. 6: rope profiles for a range of currents at H = 1 m.
# The system of paper.yaml; mean profiles over 100-600 s. Keys: scenes/README.md (sweeps).
name: fig6_profiles
description: Mean rope profiles for currents 0.15-1.5 m/s, wave height 1 m, period 10 s.
scene: paper.yaml
set:
  waves.height_m: 1.0
vary:
  current.speed_m_s: [0.15, 0.3, 0.5, 0.75, 1.0, 1.5]
