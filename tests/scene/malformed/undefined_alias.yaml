name: malformed
water: *shallow
line:
  segments:
    - {type: synthetic, length_m: 80}
