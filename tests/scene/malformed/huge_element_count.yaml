name: malformed
line:
  elements: 100000000
  segments:
    - {type: synthetic, length_m: 80}
