# A four-section arm tapering toward the tip (docs/problems.md): thicker, stiffer sections at the
# base, thinner ones that bend more sharply near the tip (a smaller actuator distance d allows a
# larger curvature at the same actuator lengths). Units: cm.
name: Four-section arm
sections:
  - {l_min: 30.0, l_max: 44.0, d: 3.2, dead_length: 5.0, radius: 5.0}   # base
  - {l_min: 27.0, l_max: 42.0, d: 2.8, dead_length: 5.0, radius: 4.5}
  - {l_min: 25.0, l_max: 40.0, d: 2.2, dead_length: 4.0, radius: 3.5}
  - {l_min: 22.0, l_max: 36.0, d: 1.6, dead_length: 3.0, radius: 2.5}   # tip
