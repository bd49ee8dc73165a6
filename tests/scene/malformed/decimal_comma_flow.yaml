name: malformed
water: {depth_m: 60,5}
line:
  segments:
    - {type: synthetic, length_m: 80}
