name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
waves: {height_m: 30, period_s: 4}
