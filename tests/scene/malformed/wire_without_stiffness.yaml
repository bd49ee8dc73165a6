name: malformed
line:
  segments:
    - {type: wire, length_m: 80}
