# A first look: two sampling planners on the planar pipe scene, 3 runs of at most 1 s each (the
# README's Python example runs it). Expected wall time: at most 6 s. Run with
#   crplan benchmark benchmarks/ompl_pipe_quick.yaml -o out/bench
name: pipe_quick
scene: ../environments/octarm6_pipe_planar.yaml
leg: goal            # start → goal directly (waypoints are not visited)
objective: path_length
runs: 3
time_limit: 1.0      # seconds per run
memory_limit: 4096   # MB per run
seed: 1
planners:
  - {planner: RRTConnect}
  - {planner: PRM}
