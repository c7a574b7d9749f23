# Scene and robot files, their meshes and maps.
crplan_module(scene PUBLIC crplan_core crplan_io ${OCTOMAP_LIBRARIES} PRIVATE yaml-cpp assimp::assimp)
target_include_directories(crplan_scene PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(crplan_scene PRIVATE
  CRPLAN_SOURCE_ENVIRONMENTS="${PROJECT_SOURCE_DIR}/environments"
  CRPLAN_INSTALLED_ENVIRONMENTS="${CMAKE_INSTALL_FULL_DATADIR}/crplan/environments")
