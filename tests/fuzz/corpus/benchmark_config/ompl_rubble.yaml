# The rubble scene (boxes, sphere, capsule, cylinder, mesh): the potential planners beside OMPL's sampling planners.
# Expected wall time: at most 280 s ≈ 5 min (planners × runs × time_limit; the
# non-optimising planners usually stop well before their limit). Run with
#   crplan benchmark benchmarks/ompl_rubble.yaml --out out/bench [--shard K/N]
name: rubble
scene: ../environments/octarm6_rubble.yaml
leg: goal            # start → goal directly (waypoints are not visited)
objective: path_length
runs: 10
time_limit: 1.0      # seconds per run
memory_limit: 4096   # MB per run
seed: 1
planners:
  - {planner: greedy_potential}
  - {planner: best_first_potential}
  - {planner: RRT}
  - {planner: RRTConnect}
  - {planner: RRTstar}
  - {planner: InformedRRTstar}
  - {planner: RRTXstatic}
  - {planner: LazyRRT}
  - {planner: BiTRRT}
  - {planner: TRRT}
  - {planner: PRM}
  - {planner: PRMstar}
  - {planner: LazyPRM}
  - {planner: LazyPRMstar}
  - {planner: KPIECE1}
  - {planner: BKPIECE1}
  - {planner: LBKPIECE1}
  - {planner: EST}
  - {planner: BiEST}
  - {planner: ProjEST}
  - {planner: SBL}
  - {planner: STRIDE}
  - {planner: PDST}
  - {planner: FMT}
  - {planner: BFMT}
  - {planner: SST}
  - {planner: BITstar}
  - {planner: ABITstar}
