# The tests: one GoogleTest binary per folder, unit/<module>/ for each module of docs/architecture.md
# and cli/ for the tests that run the `crplan` executable; helpers they share are in support/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test source lives in one of the folders below: a stray one would silently not be built.
file(GLOB CRPLAN_STRAY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CRPLAN_STRAY_TESTS)
  message(FATAL_ERROR "Test sources directly in tests/ (move them to tests/unit/<module>/ or tests/cli/): "
                      "${CRPLAN_STRAY_TESTS}")
endif()

# crplan_test(<name> <folder> LINK <targets>… [CLI] [PROPERTIES <ctest properties>…])
# crplan_test_<name> from every <folder>/test_*.cpp, linked with <targets> and GTest. CLI: the tests
# run the `crplan` executable (CRPLAN_CLI names it, and it is built first). PROPERTIES are set on
# each of its tests besides the timeout.
function(crplan_test name folder)
  cmake_parse_arguments(ARG "CLI" "" "LINK;PROPERTIES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "crplan_test(${name}): no test_*.cpp in tests/${folder}")
  endif()
  set(target crplan_test_${name})
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${target} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE CRPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The tests' own code at -O2 (the modules under test keep Release's -O3): a fifth less compile time,
  # and they run as fast (README "Build time").
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
  if(ARG_CLI)
    target_compile_definitions(${target} PRIVATE CRPLAN_CLI="$<TARGET_FILE:crplan_cli>")
    add_dependencies(${target} crplan_cli)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()

# OMPL for the tests that draw random numbers (ompl::RNG) without using a module that brings it;
# Debian's OMPL config exports variables only (no imported target).
add_library(crplan_test_ompl INTERFACE)
target_include_directories(crplan_test_ompl INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(crplan_test_ompl INTERFACE ${OMPL_LIBRARIES})

# What each folder's tests use besides the module they test: the bundled robot (scene) and the shape
# sampler (base) as inputs, independent computations as references (e.g. signed distances for
# bounds, path measures for objectives, FCL for the analytic distances), planners run through
# PlanRunner (experiment), and for the experiment tests the chart data of a real benchmark (results).
crplan_test(core unit/core LINK crplan_core crplan_scene crplan_base)
crplan_test(io unit/io LINK crplan_io)
crplan_test(scene unit/scene LINK crplan_scene crplan_collision crplan_test_ompl)
crplan_test(collision unit/collision LINK crplan_collision crplan_base fcl)
crplan_test(base unit/base LINK crplan_base crplan_potential crplan_planners crplan_experiment)
crplan_test(potential unit/potential LINK crplan_potential crplan_base)
crplan_test(planners unit/planners LINK crplan_planners crplan_experiment)
crplan_test(experiment unit/experiment LINK crplan_experiment crplan_results)
crplan_test(problems unit/problems LINK crplan_problems crplan_collision)
crplan_test(render unit/render LINK crplan_render)
crplan_test(view unit/view LINK crplan_view crplan_collision nlohmann_json::nlohmann_json)
crplan_test(teleop unit/teleop LINK crplan_teleop crplan_scene crplan_base)
crplan_test(results unit/results LINK crplan_results)
crplan_test(cluster unit/cluster LINK crplan_cluster)
crplan_test(cli cli LINK crplan_cli_commands CLI)

# browser/: the viewer pages opened in headless Chromium (Debian's chromium; software WebGL).
find_program(CRPLAN_CHROMIUM chromium)
if(CRPLAN_CHROMIUM)
  crplan_test(browser browser LINK crplan_cli_commands CLI)
  target_compile_definitions(crplan_test_browser PRIVATE CRPLAN_CHROMIUM="${CRPLAN_CHROMIUM}")
else()
  message(WARNING "chromium not found (scripts/install-deps.sh installs it): no viewer browser tests")
endif()

# slurm/: `crplan … --slurm` against a real single-node Slurm cluster that the fixture starts before
# these tests and stops after them (slurm/slurm-cluster.sh; needs root, Debian's slurm-wlm and munge).
find_program(CRPLAN_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(CRPLAN_MUNGED munged PATHS /usr/sbin)
if(CRPLAN_SLURMCTLD AND CRPLAN_MUNGED)
  set(cluster ${CMAKE_CURRENT_BINARY_DIR}/slurm-cluster)
  add_test(NAME SlurmCluster.Start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm-cluster.sh start ${cluster})
  add_test(NAME SlurmCluster.Stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm-cluster.sh stop ${cluster})
  set_tests_properties(SlurmCluster.Start PROPERTIES FIXTURES_SETUP slurm)
  set_tests_properties(SlurmCluster.Stop PROPERTIES FIXTURES_CLEANUP slurm)
  crplan_test(slurm slurm LINK crplan_cli_commands CLI
              PROPERTIES FIXTURES_REQUIRED slurm ENVIRONMENT SLURM_CONF=${cluster}/slurm.conf)
else()
  message(WARNING "slurmctld or munged not found (scripts/install-deps.sh installs them): no Slurm tests")
endif()
