name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
  clumps:
    - {at_m: 95, mass_kg: 54}
