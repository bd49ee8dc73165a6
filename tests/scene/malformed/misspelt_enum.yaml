name: malformed
line:
  segments:
    - {type: synthtic, length_m: 80}
