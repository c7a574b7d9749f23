# A problem set made by `crplan problems generate` (docs/problems.md).
family: pipes
robot: "OctArm VI"
robot_file: "octarm6"
seed: 1
parameters:
  attempts: 500
  margin: 0.5
  pipes_max: 3
  pipes_min: 1
  radius_max: 9
  radius_min: 3
  slack: 1
  tolerance: 10
problems:
  - {name: "pipes_000", scene: "pipes_000.yaml", seed: 2384021508, feasible: true, planner: "RRTConnect", iterations: 4, time_s: 0.000577976}
  - {name: "pipes_001", scene: "pipes_001.yaml", seed: 1624506621, feasible: true, planner: "RRTConnect", iterations: 11, time_s: 0.001946109}
  - {name: "pipes_002", scene: "pipes_002.yaml", seed: 3190590562, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000266396}
  - {name: "pipes_003", scene: "pipes_003.yaml", seed: 2431075675, feasible: true, planner: "RRTConnect", iterations: 15, time_s: 0.001073785}
  - {name: "pipes_004", scene: "pipes_004.yaml", seed: 1127113760, feasible: true, planner: "RRTConnect", iterations: 14, time_s: 0.009906669}
  - {name: "pipes_005", scene: "pipes_005.yaml", seed: 367598873, feasible: true, planner: "RRTConnect", iterations: 2, time_s: 0.00030626}
  - {name: "pipes_006", scene: "pipes_006.yaml", seed: 1933682814, feasible: true, planner: "RRTConnect", iterations: 2, time_s: 0.000536396}
  - {name: "pipes_007", scene: "pipes_007.yaml", seed: 1174167927, feasible: true, planner: "RRTConnect", iterations: 42, time_s: 0.011489391}
  - {name: "pipes_008", scene: "pipes_008.yaml", seed: 2740251868, feasible: true, planner: "RRTConnect", iterations: 7, time_s: 0.000755001}
  - {name: "pipes_009", scene: "pipes_009.yaml", seed: 555815541, feasible: true, planner: "RRTConnect", iterations: 9, time_s: 0.00114977}
