robot: robots/octarm6.yaml
motion: spatial
obstacles:
  - {name: pipe, type: octomap, file: ../tests/fuzz/corpus/octomap/tiny.bt, position: [0, 40, 0], rpy: [0, 0, 0], scale: 10}
start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}       # straight: s = 30, 30, 35
waypoints:
  - {xyz: [[0, 12, 30], [0, 15, 65], [0, -25, 65]]}
goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance: 15}
