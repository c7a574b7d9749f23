# Tiny projects that use an installed crplan through find_package (checked in CI): one on the
# umbrella target, one on the kinematics module alone, and one translation unit that includes
# every installed header (so no public header may need an internal one).
cmake_minimum_required(VERSION 3.16)
project(crplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(crplan REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE crplan::crplan)

add_executable(consumer_kinematics kinematics.cpp)
target_link_libraries(consumer_kinematics PRIVATE crplan::core)

get_target_property(include_dirs crplan::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/crplan/*.hpp)
set(all_headers "")
foreach(header IN LISTS headers)
  string(APPEND all_headers "#include <${header}>\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp "${all_headers}int main() { return 0; }\n")
add_executable(consumer_headers ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
target_link_libraries(consumer_headers PRIVATE crplan::crplan)
