name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80, axial_stiffness_N: 5e6}
