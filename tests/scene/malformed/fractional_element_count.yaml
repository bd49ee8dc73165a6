name: malformed
line:
  elements: 40.5
  segments:
    - {type: synthetic, length_m: 80}
