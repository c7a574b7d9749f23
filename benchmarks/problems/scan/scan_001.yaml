# scan_001: a generated problem (crplan problems generate; docs/problems.md).
robot:
  name: "OctArm VI"
  sections:
    - {l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 26.5, l_max: 44, d: 3, dead_length: 6, radius: 4.5}
    - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4, radius: 4.5}
motion: spatial
safety_margin: 0.5
obstacles:
  - {name: "sensed", type: octomap, file: "scan_001.bt", position: [0, 0, 0], scale: 1}
start: {skp: [[30.740222851026843, 0.00390148880695376, -2.5647712441290076], [33.28962194104836, 0.01075005917042673, 2.428101403140251], [45.79454407336746, 0.00652314242271698, 0.03414407589071722]]}
goal: {skp: [[38.480645978010536, 0.016090025750184686, 1.2968957572505415], [29.52634525062798, 0.028020859874784056, 1.618298594494676], [35.93364443518992, 0.024935239016673338, 1.0618396826429688]], tolerance: 10}
