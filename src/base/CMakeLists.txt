# OMPL state spaces, validity and motion checking, goals and objectives.
crplan_module(base PUBLIC crplan_collision ${OMPL_LIBRARIES})
target_include_directories(crplan_base PUBLIC ${OMPL_INCLUDE_DIRS})
target_compile_definitions(crplan_base PUBLIC CRPLAN_OMPL_VERSION="${OMPL_VERSION}")
