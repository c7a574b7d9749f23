# Programs that use crplan as a library only, without its command-line code (docs/architecture.md §4).
# Each is also a test: it exits non-zero when something it checks fails.
add_executable(example_plain_ompl example_plain_ompl.cpp)
target_link_libraries(example_plain_ompl PRIVATE crplan::planners crplan::scene)
target_compile_options(example_plain_ompl PRIVATE -Wall -Wextra)

if(CRPLAN_BUILD_TESTS)
  add_test(NAME example_plain_ompl
    COMMAND example_plain_ompl ${PROJECT_SOURCE_DIR}/environments/robots/octarm6.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/example_plain_ompl.log)
  set_tests_properties(example_plain_ompl PROPERTIES TIMEOUT 600)
endif()
