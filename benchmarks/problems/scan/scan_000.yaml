# scan_000: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "geb079_crop", type: octomap, file: "scan_000.bt", position: [-183.9362987762323, -612.6101524241585, -20], scale: 100}
start: {skp: [[32.279699666849886, 0.010956899433212843, 0.6097373664665753], [42.01172776047238, 0.0017901853197776181, -1.8111256071735558], [47.66956760180309, 0.005498000040811353, 3.0832787835145785]]}
goal: {skp: [[36.3579460095246, 0.02748969793580048, 0.3298223951718944], [33.17735682909434, 0.04591856448670852, -0.3256592867498287], [44.69202004666162, 0.08685832784788568, 1.6774538029703319]], tolerance: 10}
