name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
simulation:
  integrator: {max_step_s: 0.1, min_step_s: 0.5}
