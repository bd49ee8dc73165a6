name: malformed
line:
  elements: 99999999999999999999
  segments:
    - {type: synthetic, length_m: 80}
