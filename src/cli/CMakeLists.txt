# The `crplan` command: its commands as a library (the tests use its helpers), and main().
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# Live joysticks and the live window of `crplan teleop` (SDL2, Debian's libsdl2-dev); without it the
# command replays recorded input headless only.
find_package(SDL2 CONFIG QUIET)
if(NOT SDL2_FOUND)
  message(WARNING "SDL2 not found (scripts/install-deps.sh installs libsdl2-dev): crplan teleop without live joysticks")
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/SdlJoystick.cpp ${CMAKE_CURRENT_SOURCE_DIR}/TeleopWindow.cpp)
endif()
add_library(crplan_cli_commands STATIC ${sources})
target_include_directories(crplan_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crplan_cli_commands PUBLIC crplan CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(crplan_cli_commands PRIVATE -Wall -Wextra)
# The commands share CLI11's, nlohmann-json's and OMPL's headers, whose instantiation and optimisation
# are most of their compile time: 8 to a translation unit, they compile in 69 s of CPU instead of 187 s
# (README "Build time").
if(CRPLAN_UNITY_BUILD)
  set_target_properties(crplan_cli_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
if(SDL2_FOUND)
  target_link_libraries(crplan_cli_commands PUBLIC SDL2::SDL2)
  target_compile_definitions(crplan_cli_commands PUBLIC CRPLAN_HAVE_SDL2)
endif()

add_executable(crplan_cli main.cpp)
set_target_properties(crplan_cli PROPERTIES OUTPUT_NAME crplan RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(crplan_cli PRIVATE crplan_cli_commands)
target_compile_options(crplan_cli PRIVATE -Wall -Wextra)
target_compile_definitions(crplan_cli PRIVATE CRPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS crplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
