name: malformed
line:
  segments:
    - type: synthetic
      length_m: 80
      lenght_m: 90
