# scan_004: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "sensed", type: octomap, file: "scan_004.bt", position: [0, 0, 0], scale: 1}
start: {skp: [[33.56733380773333, 0.0074929011440900955, -0.46169991624232587], [29.30976271055292, 0.004573305523997159, 0.09368352022634152], [40.56134475935949, 0.014951545207149086, 3.0068162596909485]]}
goal: {skp: [[32.527042339660326, 0.030435931655580586, -2.9478638926308567], [37.27724351782357, 0.04269225946904867, -2.0738001932328154], [40.51031475373915, 0.051959919624532745, -2.3466845024262755]], tolerance: 10}
