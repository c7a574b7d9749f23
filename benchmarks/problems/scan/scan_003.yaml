# scan_003: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "geb079_crop", type: octomap, file: "scan_003.bt", position: [-1575.2123362799675, 332.3465593133661, -20], scale: 100}
start: {skp: [[39.07954685552847, 0.003478108921939643, 0.5790201364959624], [43.396115698567684, 0.0006304664307916325, 1.7647915569132735], [47.994204563237815, 0.013598657364000132, -0.3560480740490619]]}
goal: {skp: [[34.76753555853239, 0.025272737532812242, 1.6637060750292143], [39.56291595391788, 0.024808487444140284, 1.245582765982208], [51.1099717933522, 0.02182373856690683, -1.6116580434565018]], tolerance: 10}
