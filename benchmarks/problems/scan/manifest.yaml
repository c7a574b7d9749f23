# A problem set made by `crplan problems generate` (docs/problems.md).
family: scan
robot: "OctArm VI"
robot_file: "octarm6"
seed: 1
parameters:
  attempts: 500
  crop: 1.1
  margin: 0.5
  min_voxels: 200
  resolution: 3
  sensor_share: 0.5
  slack: 1
  tolerance: 10
problems:
  - {name: "scan_000", scene: "scan_000.yaml", seed: 2384021508, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000601079}
  - {name: "scan_001", scene: "scan_001.yaml", seed: 1624506621, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.00300143}
  - {name: "scan_002", scene: "scan_002.yaml", seed: 3190590562, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.002161698}
  - {name: "scan_003", scene: "scan_003.yaml", seed: 2431075675, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.001025435}
  - {name: "scan_004", scene: "scan_004.yaml", seed: 1127113760, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.002318045}
  - {name: "scan_005", scene: "scan_005.yaml", seed: 367598873, feasible: true, planner: "RRTConnect", iterations: 5, time_s: 0.000760833}
  - {name: "scan_006", scene: "scan_006.yaml", seed: 1933682814, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.001772751}
  - {name: "scan_007", scene: "scan_007.yaml", seed: 1174167927, feasible: true, planner: "RRTConnect", iterations: 73, time_s: 0.010563465}
  - {name: "scan_008", scene: "scan_008.yaml", seed: 2740251868, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.003264237}
  - {name: "scan_009", scene: "scan_009.yaml", seed: 555815541, feasible: true, planner: "RRTConnect", iterations: 1, time_s: 0.000609695}
