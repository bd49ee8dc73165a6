name: malformed
line:
  segments:
    - {type: synthetic, length_m: 1e308}
