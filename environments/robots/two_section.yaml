# A two-section arm (docs/problems.md): OctArm VI without its middle section, the base and tip
# sections as they are, so that generated problem sets are not about one arm only. Units: cm.
name: Two-section arm
sections:
  - {l_min: 28.0, l_max: 42.0, d: 3.0,    dead_length: 6.0, radius: 4.5}   # base
  - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4.0, radius: 4.5}   # tip
