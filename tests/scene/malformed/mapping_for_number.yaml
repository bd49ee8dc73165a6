name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
water:
  depth_m: {value: 60}
