# scan_007: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "geb079_crop", type: octomap, file: "scan_007.bt", position: [-2690.440696244987, 339.3266544838056, -20], scale: 100}
start: {skp: [[40.897735918561686, 0.0007454953598818861, -0.4223038787743043], [40.83746238017429, 0.004803816760220591, -0.15888367687770222], [37.936366511201676, 0.010962828830197937, 0.6337296650036515]]}
goal: {skp: [[34.83517422891448, 0.03034262734561756, -2.9267324631626943], [28.852078478875818, 0.028983550119306346, 2.8565204724925684], [47.057526585736554, 0.06272554717492965, -2.679975473567632]], tolerance: 10}
