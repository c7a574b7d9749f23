# The bundled problem suite (benchmarks/problems/, docs/problems.md): ten generated OctArm VI problems
# of each family, start → goal, every registered planner, one run each. Expected wall time: at most
# 50 problems × 28 planners × 1 s ≈ 25 min (most planners stop well before their limit). Run with
#   crplan benchmark benchmarks/ompl_problems_all.yaml --out out/problems [--shard K/N | --slurm --shards N]
# Results per family: out/problems/problems_all.families.md, .family-<family>.png/.pdf and the
# per-family section of .html; the Planner Arena database's runs carry `problem` and `family`.
name: problems_all
problems: [problems/pipes, problems/shelf, problems/clutter, problems/opening, problems/scan]
objective: path_length
runs: 1              # per planner and problem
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
