name: malformed
water:
	depth_m: 60
line:
  segments:
    - {type: synthetic, length_m: 80}
