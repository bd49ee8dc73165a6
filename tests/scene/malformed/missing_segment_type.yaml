name: malformed
line:
  segments:
    - {length_m: 80}
