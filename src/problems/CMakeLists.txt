# Generated benchmark problem sets: the families, their certified scenes, manifests and feasibility.
crplan_module(problems PUBLIC crplan_scene PRIVATE crplan_collision crplan_planners crplan_io yaml-cpp
               nlohmann_json::nlohmann_json)
