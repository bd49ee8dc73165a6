name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
waves: {height_m: 1, period_s: 1.0e308}
