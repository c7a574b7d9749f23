# scan_006: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "sensed", type: octomap, file: "scan_006.bt", position: [0, 0, 0], scale: 1}
start: {skp: [[35.85695175550331, 0.006735400030992046, 0.9622439374290588], [32.85982501726431, 0.002033428474127234, 2.9410421715329056], [44.522232670804584, 0.011603000065931035, -1.96282252389881]]}
goal: {skp: [[32.16222888632815, 0.018512765341294812, -2.3031799144457468], [28.331809090300016, 0.014866849594399413, -2.7328615662624167], [46.27499547425323, 0.07874729755888457, 2.1180146930952013]], tolerance: 10}
