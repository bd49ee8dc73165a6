name: malformed
water:
  depth_m: 60
 density_kg_m3: 1025
