name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
video:
  tension_min_N: 500
