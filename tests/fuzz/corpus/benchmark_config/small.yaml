name: small.run-1
scene: octarm6_pipe_planar.yaml
leg: waypoints[0]
runs: 2
time_limit: 0.5
memory_limit: 100
seed: 4294967295
objective: clearance
simplify: true
planners:
  - {planner: RRTConnect, label: a, parameters: {range: 5, intermediate_states: 0}}
  - {planner: greedy_potential, label: b, parameters: {step: .nan}}
