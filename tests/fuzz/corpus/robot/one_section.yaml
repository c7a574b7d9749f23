name: one
sections:
  - {l_min: 28, l_max: 42, d: 3, dead_length: 0, radius: 4.5}
