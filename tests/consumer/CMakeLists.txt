# A tiny project that uses an installed crplan through find_package (checked in CI).
cmake_minimum_required(VERSION 3.16)
project(crplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(crplan REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE crplan::crplan)
