name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
buoy:
  mass_kg: 300
  diamter_m: 1.0
