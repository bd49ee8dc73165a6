,ame: 
vary:
  current.speed_m_s: [0.5, 1.0]
