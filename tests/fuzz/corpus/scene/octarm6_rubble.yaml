# OctArm VI in a collapsed shelf: a tilted shelf board over rubble (a rotated slab, a boulder, a
# rock mesh), a bent rebar across the front and a broken pipe stub behind. The goal puts the tip
# under the shelf board, between the board and the rock; the rebar crosses the direct way there
# (interpolating start to goal hits it), so the arm has to bend around it.
# By construction (tests/unit/scene/test_scene_loader.cpp): start and goal within the Jones limits,
# and every backbone sample (16 per section) is more than radius + 2 cm from every obstacle. Units: cm.
robot: robots/octarm6.yaml
motion: spatial
obstacles:
  - {name: shelf, type: box, center: [0, -62, 72], size: [70, 45, 3], rpy: [0.12, 0, 0.1]}
  - {name: slab, type: box, center: [38, -22, 14], size: [30, 20, 28], rpy: [0.3, 0.2, 0.6]}
  - {name: boulder, type: sphere, center: [-32, -38, 18], radius: 12}
  - {name: rebar, type: capsule, a: [-40, 10, 50], b: [20, -25, 95], radius: 2.5}
  - {name: stub, type: cylinder, center: [-28, 25, 40], axis: [0.3, 1, 0.2], radius: 6, length: 40}
  - {name: rock, type: mesh, file: meshes/rock.stl, position: [18, -52, 20], rpy: [0, 0, 0.7], scale: 14}
start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}
goal: {xyz: [[2, -4, 33], [6, -26, 58], [10, -62, 46]], tolerance: 15}
