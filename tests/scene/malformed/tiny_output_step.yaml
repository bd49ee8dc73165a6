name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
simulation:
  output_dt_s: 1.0e-300
