name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
current:
  speed_m_s: 0,3
