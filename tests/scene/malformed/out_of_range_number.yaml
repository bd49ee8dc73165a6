name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
buoy: {mass_kg: 1e400}
