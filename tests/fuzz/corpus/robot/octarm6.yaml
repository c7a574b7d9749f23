# OctArm VI "Master" (docs/kinematics.md §1, the thesis' reference robot). Units: cm.
# radius: the thesis used 4.5 cm for the whole arm's collision body.
name: OctArm VI
sections:
  - {l_min: 28.0, l_max: 42.0, d: 3.0,    dead_length: 6.0, radius: 4.5}   # base
  - {l_min: 26.5, l_max: 44.0, d: 3.0,    dead_length: 6.0, radius: 4.5}   # middle
  - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4.0, radius: 4.5}   # tip
