# scan_009: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "geb079_crop", type: octomap, file: "scan_009.bt", position: [-2882.5978859633883, -225.55236354277417, -20], scale: 100}
start: {skp: [[30.34328978701646, 0.00357146630251538, 2.3479270537859325], [30.63336811569619, 0.004508350051494788, 2.1823944163547324], [38.690124959128454, 0.007533346276246931, -0.47423494954346523]]}
goal: {skp: [[28.596700870826915, 0.006991889206572003, -3.132917694728921], [32.99637291824003, 0.06645152653866239, -1.1752761206371054], [51.35353827845425, 0.008427351426881108, 1.022464868952726]], tolerance: 10}
