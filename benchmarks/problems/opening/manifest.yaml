# A problem set made by `crplan problems generate` (docs/problems.md).
family: opening
robot: "OctArm VI"
robot_file: "octarm6"
seed: 1
parameters:
  attempts: 500
  hole: 34
  margin: 0.5
  plate: 200
  slack: 1
  thickness: 3
  tolerance: 10
problems:
  - {name: "opening_000", scene: "opening_000.yaml", seed: 2384021508, feasible: true, planner: "RRTConnect", iterations: 9548, time_s: 0.639187536}
  - {name: "opening_001", scene: "opening_001.yaml", seed: 1624506621, feasible: true, planner: "RRTConnect", iterations: 19, time_s: 0.001186309}
  - {name: "opening_002", scene: "opening_002.yaml", seed: 3190590562, feasible: true, planner: "RRTConnect", iterations: 264, time_s: 0.007240205}
  - {name: "opening_003", scene: "opening_003.yaml", seed: 2431075675, feasible: true, planner: "RRTConnect", iterations: 5240, time_s: 0.244561859}
  - {name: "opening_004", scene: "opening_004.yaml", seed: 1127113760, feasible: true, planner: "RRTConnect", iterations: 2683, time_s: 0.067687697}
  - {name: "opening_005", scene: "opening_005.yaml", seed: 367598873, feasible: true, planner: "RRTConnect", iterations: 4699, time_s: 0.19517702}
  - {name: "opening_006", scene: "opening_006.yaml", seed: 1933682814, feasible: true, planner: "RRTConnect", iterations: 5952, time_s: 0.2578238}
  - {name: "opening_007", scene: "opening_007.yaml", seed: 1174167927, feasible: true, planner: "RRTConnect", iterations: 969, time_s: 0.053670975}
  - {name: "opening_008", scene: "opening_008.yaml", seed: 2740251868, feasible: true, planner: "RRTConnect", iterations: 989, time_s: 0.065553601}
  - {name: "opening_009", scene: "opening_009.yaml", seed: 555815541, feasible: true, planner: "RRTConnect", iterations: 14207, time_s: 0.973120178}
