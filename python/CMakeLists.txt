# The `crplan` Python module (pybind11, NumPy arrays): the compiled part crplan._crplan and the
# package around it. Importable from the build tree (<build>/python on PYTHONPATH) and installed
# into the interpreter's platform site-packages under the install prefix.
pybind11_add_module(_crplan MODULE
  src/Module.cpp src/Errors.cpp src/Arrays.cpp src/KinematicsBindings.cpp src/SceneBindings.cpp
  src/PlanningBindings.cpp src/PotentialBindings.cpp src/SweepBindings.cpp src/BenchmarkBindings.cpp
  src/RenderBindings.cpp src/ViewBindings.cpp src/FileBindings.cpp src/FilePath.cpp src/PathFileBindings.cpp
  src/ProblemBindings.cpp)
target_link_libraries(_crplan PRIVATE crplan_problems crplan_results crplan_experiment crplan_planners crplan_render crplan_view crplan_scene
  crplan_io crplan_core)
target_compile_options(_crplan PRIVATE -Wall -Wextra)

# The package in the build tree: the extension next to the pure-Python files.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/crplan)
set_target_properties(_crplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files crplan/__init__.py crplan/__init__.pyi crplan/py.typed crplan/_scene_builder.py crplan/_benchmark.py
  crplan/_view.py crplan/_status.py crplan/_problems.py)
foreach(file ${package_files})
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()

# Relative to the prefix, so that `cmake --install --prefix P` puts it under P: lib/pythonX.Y/ and
# the interpreter's own folder name (Debian: dist-packages, which its site.py searches there).
get_filename_component(site_name ${Python3_SITEARCH} NAME)
set(CRPLAN_PYTHON_INSTALL_DIR
  ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site_name}
  CACHE STRING "Where the crplan Python package is installed, relative to the install prefix")
install(TARGETS _crplan LIBRARY DESTINATION ${CRPLAN_PYTHON_INSTALL_DIR}/crplan)
install(FILES ${package_files} DESTINATION ${CRPLAN_PYTHON_INSTALL_DIR}/crplan)

if(CRPLAN_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CRPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};CRPLAN_EXE=$<TARGET_FILE:crplan_cli>;CRPLAN_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()
