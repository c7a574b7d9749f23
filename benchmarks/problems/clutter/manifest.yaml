# A problem set made by `crplan problems generate` (docs/problems.md).
family: clutter
robot: "OctArm VI"
robot_file: "octarm6"
seed: 1
parameters:
  attempts: 500
  count: 12
  margin: 0.5
  size_max: 12
  size_min: 4
  slack: 1
  tolerance: 10
problems:
  - {name: "clutter_000", scene: "clutter_000.yaml", seed: 2384021508, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000373669}
  - {name: "clutter_001", scene: "clutter_001.yaml", seed: 1624506621, feasible: true, planner: "RRTConnect", iterations: 3, time_s: 0.000261155}
  - {name: "clutter_002", scene: "clutter_002.yaml", seed: 3190590562, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000116981}
  - {name: "clutter_003", scene: "clutter_003.yaml", seed: 2431075675, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000341988}
  - {name: "clutter_004", scene: "clutter_004.yaml", seed: 1127113760, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000160854}
  - {name: "clutter_005", scene: "clutter_005.yaml", seed: 367598873, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000236869}
  - {name: "clutter_006", scene: "clutter_006.yaml", seed: 1933682814, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000128203}
  - {name: "clutter_007", scene: "clutter_007.yaml", seed: 1174167927, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000151337}
  - {name: "clutter_008", scene: "clutter_008.yaml", seed: 2740251868, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000144765}
  - {name: "clutter_009", scene: "clutter_009.yaml", seed: 555815541, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000118674}
