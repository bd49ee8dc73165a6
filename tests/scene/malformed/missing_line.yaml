name: malformed
water: {depth_m: 60}
