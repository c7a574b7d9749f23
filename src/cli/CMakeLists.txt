# The `crplan` command: its commands as a library (the tests use its helpers), and main().
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(crplan_cli_commands STATIC ${sources})
target_include_directories(crplan_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crplan_cli_commands PUBLIC crplan CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
target_compile_options(crplan_cli_commands PRIVATE -Wall -Wextra)

add_executable(crplan_cli main.cpp)
set_target_properties(crplan_cli PROPERTIES OUTPUT_NAME crplan RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(crplan_cli PRIVATE crplan_cli_commands)
target_compile_options(crplan_cli PRIVATE -Wall -Wextra)
install(TARGETS crplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
