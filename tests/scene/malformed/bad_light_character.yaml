# A spar whose lantern's character has no unit on its period.
name: bad_light_character
buoy:
  model: spar
  mass_kg: 1000
  cylinders:
    - {length_m: 4.0, diameter_m: 0.35}
    - {length_m: 1.6, diameter_m: 1.2}
    - {length_m: 3.4, diameter_m: 0.30}
  centre_of_mass_m: 1.8
  radius_of_gyration_m: 2.2
  yaw_radius_of_gyration_m: 0.30
  light: {height_m: 9.2, character: Fl(2) 10}
line:
  segments: [{type: chain, length_m: 100, diameter_m: 0.0302, mass_per_length_kg_m: 5.6, axial_stiffness_N: 2.19e7}]
