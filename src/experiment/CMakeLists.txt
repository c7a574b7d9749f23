# Planning runs, path measures, OMPL benchmarks and the thesis sweep.
crplan_module(experiment PUBLIC crplan_planners crplan_io PRIVATE yaml-cpp Boost::headers Threads::Threads
               nlohmann_json::nlohmann_json)

target_link_libraries(crplan_experiment PRIVATE crplan_problems)  # problem sets in benchmark files
