name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
water: [60, 1025]
