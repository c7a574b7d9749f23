# The thesis experiment (docs/experiment.md) in its planar form: as octarm6_pipe.yaml, every section bending
# in the base YZ plane only (the pipe lies along x, so the problem is planar). Units: cm.
robot: robots/octarm6.yaml
motion: planar_yz
obstacles:
  - {name: pipe, type: cylinder, center: [0, -30, 80], axis: [1, 0, 0], radius: 8.5, length: .inf}
start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}       # straight: s = 30, 30, 35
waypoints:
  - {xyz: [[0, 12, 30], [0, 15, 65], [0, -25, 65]]}
goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance: 15}
