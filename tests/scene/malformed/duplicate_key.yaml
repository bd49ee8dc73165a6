name: malformed
water:
  depth_m: 60
  depth_m: 50
line:
  segments:
    - {type: synthetic, length_m: 80}
