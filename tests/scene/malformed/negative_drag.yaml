name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
buoy: {drag_x: -1.2}
