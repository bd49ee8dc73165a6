name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
simulation: {element_tensions: yes}
