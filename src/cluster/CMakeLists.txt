# Sharded benchmarks and sweeps as Slurm jobs (benchmarks/README.md, "Slurm"): the job scripts, their
# submission and following with the cluster's own commands, and a shard's progress from its journal.
crplan_module(cluster PUBLIC crplan_experiment crplan_io)
