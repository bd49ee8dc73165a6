line:
  segments:
    - {type: synthetic, length_m: 80}
