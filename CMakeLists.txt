cmake_minimum_required(VERSION 3.16)
project(crplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CRPLAN_BUILD_TESTS "Build the unit tests" ON)
option(CRPLAN_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(CRPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRPLAN_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz/ (Clang; ASan and UBSan everywhere)" OFF)
option(CRPLAN_UNITY_BUILD "Compile the command-line code a batch of files at a time: a third of the CPU time \
of a fresh build of it; OFF rebuilds only the edited file" ON)

if(CRPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every module gets libFuzzer's coverage instrumentation and the sanitizers; only the targets of
# tests/fuzz/ link libFuzzer's main(). UB aborts, so the fuzzer counts it as a crash.
if(CRPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRPLAN_BUILD_FUZZERS needs Clang (e.g. CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Debian's OMPL config exports variables only (no imported target).
find_package(ompl REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED) # OctoMap's distance transform: the potentials' distance fields
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_subdirectory(src)

# The Python bindings (python/), with Debian's interpreter: pybind11-dev and python3-numpy belong to
# /usr/bin/python3, not to another python3 that may come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
set(crplan_python_default OFF)
# Not under the sanitizers (nor in the fuzz build): the interpreter is not instrumented, so ASan would have to be preloaded into it.
if(Python3_FOUND AND pybind11_FOUND AND NOT CRPLAN_SANITIZE AND NOT CRPLAN_BUILD_FUZZERS)
  set(crplan_python_default ON)
endif()
option(CRPLAN_BUILD_PYTHON "Build the crplan Python module (needs Python 3, NumPy and pybind11)"
  ${crplan_python_default})

install(DIRECTORY environments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crplan/environments)
install(EXPORT crplanTargets NAMESPACE crplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crplan)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/crplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/crplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/crplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/crplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crplan)

if(CRPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(), so that the examples' and the Python module's tests are registered.
add_subdirectory(examples)
if(CRPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CRPLAN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(CRPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB CRPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
  if(CRPLAN_BENCH_SOURCES)
    add_executable(crplan_benchmarks ${CRPLAN_BENCH_SOURCES})
    target_link_libraries(crplan_benchmarks PRIVATE crplan benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()
