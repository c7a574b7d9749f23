# scan_005: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "geb079_crop", type: octomap, file: "scan_005.bt", position: [425.1477685481108, 100.82764284983865, -20], scale: 100}
start: {skp: [[41.865260741030774, 9.28597775580206e-05, 1.109763456664437], [41.42621208639902, 0.0015612458457364847, 0.3285608469417953], [44.22552185655698, 0.022372840281008975, 1.2216495584625555]]}
goal: {skp: [[35.1122207537638, 0.046653644267592, 1.0644902459249312], [32.461803795356005, 0.05368848303385115, -0.6979969401806798], [52.86454881298662, 0.004219683431018328, 3.0332216529360307]], tolerance: 10}
