# scan_008: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "sensed", type: octomap, file: "scan_008.bt", position: [0, 0, 0], scale: 1}
start: {skp: [[33.26963352571884, 0.006318299685475853, -2.6053231634606098], [31.76673916547932, 0.006602789447771114, -2.3251821183420316], [36.31758600386072, 0.007594072852244373, -2.683403530530887]]}
goal: {skp: [[33.95563513087953, 0.05106715348858514, 0.22845418943775186], [37.18555304468612, 0.07295648769320556, 1.3265103068887676], [52.27462836842185, 0.0063822239722122346, -1.496504135847129]], tolerance: 10}
