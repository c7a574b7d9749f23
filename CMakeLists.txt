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

if(CRPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Debian's OMPL config exports variables only (no imported target); wrap them in one.
find_package(ompl REQUIRED)
add_library(crplan_ompl INTERFACE)
target_include_directories(crplan_ompl INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(crplan_ompl INTERFACE ${OMPL_LIBRARIES})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

file(GLOB CRPLAN_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/*.cpp)

add_library(crplan ${CRPLAN_SOURCES})
add_library(crplan::crplan ALIAS crplan)
target_include_directories(crplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(crplan
  PUBLIC ${OMPL_LIBRARIES} Eigen3::Eigen fcl ${OCTOMAP_LIBRARIES} yaml-cpp Threads::Threads
  PRIVATE assimp::assimp PkgConfig::CAIRO OpenMP::OpenMP_CXX)
# glibc's vector math library (part of libc6-dev on Debian) for the IK's atan2 (VectorMath.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(CRPLAN_LIBMVEC mvec)
endif()
if(CRPLAN_LIBMVEC)
  target_link_libraries(crplan PRIVATE mvec)
  target_compile_definitions(crplan PRIVATE CRPLAN_HAVE_LIBMVEC)
endif()
target_compile_definitions(crplan PUBLIC CRPLAN_OMPL_VERSION="${OMPL_VERSION}")
target_compile_definitions(crplan PRIVATE
  CRPLAN_SOURCE_ENVIRONMENTS="${CMAKE_CURRENT_SOURCE_DIR}/environments"
  CRPLAN_INSTALLED_ENVIRONMENTS="${CMAKE_INSTALL_FULL_DATADIR}/crplan/environments")
target_compile_options(crplan PRIVATE -Wall -Wextra)
# Floating-point exceptions are never unmasked here, so comparisons may be evaluated
# speculatively: GCC then turns the branch-free min/max of the distance loops into vector
# selects. Results are unchanged (this is not -ffast-math); Clang assumes it by default.
# -Wno-psabi: GCC notes that 32-byte vectors (Lanes4) pass differently with and without AVX;
# the functions that take or return them are inline and internal, so no ABI is involved.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(crplan PRIVATE -fno-trapping-math -Wno-psabi)
endif()
set_target_properties(crplan PROPERTIES EXPORT_NAME crplan)

file(GLOB CRPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(crplan_cli ${CRPLAN_CLI_SOURCES})
set_target_properties(crplan_cli PROPERTIES OUTPUT_NAME crplan)
target_link_libraries(crplan_cli PRIVATE crplan CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_options(crplan_cli PRIVATE -Wall -Wextra)

install(TARGETS crplan EXPORT crplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS crplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/crplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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
  find_package(GTest REQUIRED)
  file(GLOB CRPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(crplan_tests ${CRPLAN_TEST_SOURCES})
  target_link_libraries(crplan_tests PRIVATE crplan GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::CAIRO)
  target_compile_definitions(crplan_tests PRIVATE
    CRPLAN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    CRPLAN_CLI="$<TARGET_FILE:crplan_cli>")
  add_dependencies(crplan_tests crplan_cli)
  include(GoogleTest)
  gtest_discover_tests(crplan_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

if(CRPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB CRPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
  if(CRPLAN_BENCH_SOURCES)
    add_executable(crplan_benchmarks ${CRPLAN_BENCH_SOURCES})
    target_link_libraries(crplan_benchmarks PRIVATE crplan benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()
