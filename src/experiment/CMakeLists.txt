# Planning runs, path measures, path files, OMPL benchmarks, the thesis sweep and the perf measurements.
crplan_module(experiment PUBLIC crplan_planners crplan_io nlohmann_json::nlohmann_json PRIVATE yaml-cpp Boost::headers
               Threads::Threads)

target_link_libraries(crplan_experiment PRIVATE crplan_problems)  # problem sets in benchmark files
