# scan_002: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "sensed", type: octomap, file: "scan_002.bt", position: [0, 0, 0], scale: 1}
start: {skp: [[31.30269125161087, 0.008463487887628084, 2.655837752177497], [32.40010275375981, 0.005066956134689404, 0.9767408595498965], [35.33055444821541, 0.006904736819104378, -0.6228797400007271]]}
goal: {skp: [[39.98864867006566, 0.019746548050776535, 1.4794225347945549], [33.17293342309614, 0.05155873060914266, -2.621292710455496], [51.92428911990587, 0.025745032823697157, -2.6311519028899486]], tolerance: 10}
