# The libFuzzer targets (tests/fuzz/README.md): one per input parser, each linking only the module
# that parser lives in. The whole tree is instrumented by CRPLAN_BUILD_FUZZERS (top-level CMakeLists);
# only these link libFuzzer's runtime and main().
add_custom_target(crplan_fuzzers)

function(crplan_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(crplan_fuzzers ${name})
endfunction()

crplan_fuzzer(fuzz_scene crplan_scene)
crplan_fuzzer(fuzz_robot crplan_scene yaml-cpp)
crplan_fuzzer(fuzz_benchmark_config crplan_experiment crplan_scene)
crplan_fuzzer(fuzz_path_file crplan_experiment crplan_scene)
crplan_fuzzer(fuzz_octomap crplan_scene)
crplan_fuzzer(fuzz_mesh crplan_scene)
crplan_fuzzer(fuzz_rows crplan_cli_commands)
crplan_fuzzer(fuzz_planner_parameters crplan_planners crplan_scene)
crplan_fuzzer(fuzz_teleop_input crplan_teleop)
crplan_fuzzer(fuzz_teleop_mapping crplan_teleop crplan_scene)
crplan_fuzzer(fuzz_trajectory_file crplan_teleop crplan_scene)
crplan_fuzzer(fuzz_run_journal crplan_experiment)
crplan_fuzzer(fuzz_distance_field crplan_collision)
