name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
seabed: {stiffness_N_m: .inf}
