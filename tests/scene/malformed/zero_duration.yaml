name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
simulation:
  duration_s: 0
