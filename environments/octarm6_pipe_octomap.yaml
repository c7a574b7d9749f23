# The thesis experiment (docs/experiment.md) with the pipe given as an occupancy map instead of a cylinder.
# maps/octarm6_pipe.bt was made from octarm6_pipe.yaml by
#   crplan voxelize environments/octarm6_pipe.yaml --resolution 0.5 -o environments/maps/octarm6_pipe.bt
# 0.5 cm voxels, in cm (so scale 1), occupied iff the voxel centre is within half a voxel diagonal of
# the pipe; the infinite pipe is clipped to the scene's bounds (the arm's reach, x in ±155.5).
# Voxels inflate the pipe by up to one voxel diagonal (0.87 cm here); at 1 cm (1.7 cm) the thesis
# waypoint, 0.94 cm clear of the true pipe, would touch the map.
robot: robots/octarm6.yaml
motion: spatial
obstacles:
  - {name: pipe, type: octomap, file: maps/octarm6_pipe.bt, position: [0, 0, 0], rpy: [0, 0, 0], scale: 1}
start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}       # straight: s = 30, 30, 35
waypoints:
  - {xyz: [[0, 12, 30], [0, 15, 65], [0, -25, 65]]}
goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance: 15}
