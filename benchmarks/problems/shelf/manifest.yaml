# A problem set made by `crplan problems generate` (docs/problems.md).
family: shelf
robot: "OctArm VI"
robot_file: "octarm6"
seed: 1
parameters:
  attempts: 500
  board: 2
  depth: 45
  height: 34
  margin: 0.5
  rows: 3
  slack: 1
  tolerance: 10
  width: 60
problems:
  - {name: "shelf_000", scene: "shelf_000.yaml", seed: 2384021508, feasible: true, planner: "RRTConnect", iterations: 64, time_s: 0.002608816}
  - {name: "shelf_001", scene: "shelf_001.yaml", seed: 1624506621, feasible: true, planner: "RRTConnect", iterations: 24, time_s: 0.001084826}
  - {name: "shelf_002", scene: "shelf_002.yaml", seed: 3190590562, feasible: true, planner: "RRTConnect", iterations: 188, time_s: 0.005423952}
  - {name: "shelf_003", scene: "shelf_003.yaml", seed: 2431075675, feasible: true, planner: "RRTConnect", iterations: 24, time_s: 0.001255199}
  - {name: "shelf_004", scene: "shelf_004.yaml", seed: 1127113760, feasible: true, planner: "RRTConnect", iterations: 33, time_s: 0.001445871}
  - {name: "shelf_005", scene: "shelf_005.yaml", seed: 367598873, feasible: true, planner: "RRTConnect", iterations: 32, time_s: 0.001546061}
  - {name: "shelf_006", scene: "shelf_006.yaml", seed: 1933682814, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000250435}
  - {name: "shelf_007", scene: "shelf_007.yaml", seed: 1174167927, feasible: true, planner: "RRTConnect", iterations: 5, time_s: 0.001169949}
  - {name: "shelf_008", scene: "shelf_008.yaml", seed: 2740251868, feasible: true, planner: "RRTConnect", iterations: 41, time_s: 0.005952013}
  - {name: "shelf_009", scene: "shelf_009.yaml", seed: 555815541, feasible: true, planner: "RRTConnect", iterations: 190, time_s: 0.016849061}
