# The modules, each depending only on what it uses (docs/architecture.md).
include(CrplanModule)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(collision)
add_subdirectory(base)
add_subdirectory(potential)
add_subdirectory(planners)
add_subdirectory(problems)
add_subdirectory(experiment)
add_subdirectory(render)
add_subdirectory(view)
add_subdirectory(teleop)
add_subdirectory(results)
add_subdirectory(cluster)

# The umbrella target: every module.
add_library(crplan INTERFACE)
add_library(crplan::crplan ALIAS crplan)
target_link_libraries(crplan INTERFACE crplan_core crplan_io crplan_scene crplan_collision crplan_base crplan_potential
  crplan_planners crplan_problems crplan_experiment crplan_render crplan_view crplan_teleop crplan_results crplan_cluster)
install(TARGETS crplan EXPORT crplanTargets)

add_subdirectory(cli)
