name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
buoy: {mass_kg: 5000, diameter_m: 1.0, height_m: 4.0}
