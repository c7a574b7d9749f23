# crplan_module(<name> [PUBLIC <targets>…] [PRIVATE <targets>…])
# One library per module (docs/architecture.md): the sources of src/<name>/, headers under
# include/crplan/<name>/ (internals in detail/, not installed), exported as crplan::<name>.
function(crplan_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(target crplan_${name})
  add_library(${target} ${sources})
  add_library(crplan::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  # Floating-point exceptions are never unmasked here, so comparisons may be evaluated
  # speculatively: GCC then turns the branch-free min/max of the distance loops into vector
  # selects. Results are unchanged (this is not -ffast-math); Clang assumes it by default.
  # -Wno-psabi: GCC notes that 32-byte vectors (Lanes4) pass differently with and without AVX;
  # the functions that take or return them are inline and internal, so no ABI is involved.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-trapping-math -Wno-psabi)
  endif()
  install(TARGETS ${target} EXPORT crplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/crplan/${name}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crplan PATTERN detail EXCLUDE)
endfunction()
