# OctArm VI in a real building: the laser-scanned floor of building 079, University of Freiburg
# (maps/geb079.bt, OctoMap's example map, 8 cm voxels, metres; see maps/README.md).
#
# Where the arm stands: in the corridor (it runs along the map's x axis, walls at y ≈ -1.2 m and
# +1.3 m), in front of the doorway in the south wall at map x = 15.28..15.84 m (open up to 2.4 m),
# 0.5 m from the wall, with its base 12 cm above the corridor floor (floor voxels end at map
# z = 0.08 m), as on a small mobile base. The map is shifted instead of the robot (position below:
# base at map (15.56, -0.70, 0.20) m), so the robot's base is the world origin, z up, and the
# end-points below read like the thesis' ones. The map's scale 100 turns metres into cm.
#
# The goal reaches through the doorway and curls behind the wall to the right of it (tip 0.6 m
# above the floor, 1.1 m beyond the base, 0.4 m sideways); the direct interpolation from the start
# runs into that wall. By construction (tests/unit/scene/test_scene_loader.cpp): start and goal
# within the Jones limits, and no occupied voxel centre within radius + 5 cm + the voxel
# half-diagonal (6.9 cm) of any backbone sample. Units: cm.
robot: robots/octarm6.yaml
motion: spatial
obstacles:
  - {name: geb079, type: octomap, file: maps/geb079.bt, position: [-1556, 70, -20], rpy: [0, 0, 0], scale: 100}
start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}
goal: {xyz: [[2.3, -22.7, 25.7], [7.9, -71.1, 32.9], [39.7, -109.7, 49.0]], tolerance: 15}
