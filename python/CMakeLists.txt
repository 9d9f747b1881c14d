# The Python package `musco` (pybind11): the compiled module _musco plus the pure-Python package
# in python/musco, both placed in ${PROJECT_BINARY_DIR}/python so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import musco"
# works straight after the build (docs/python.md). Debian's NumPy and pandas install for
# /usr/bin/python3 only (a pyenv python3 on PATH does not see them: docs/platform.md), so that
# interpreter is the default; pass -DPython3_EXECUTABLE=... to build for another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# pybind11 2.10 uses FindPython's Python3 once it has been found (pybind11NewTools).
find_package(pybind11 2.10 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/musco)
file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO or stripping (the static layers below are not LTO objects).
pybind11_add_module(_musco MODULE NO_EXTRAS ${module_sources}
  # The command line's option checks and failure messages, so that Python reports the same.
  ${PROJECT_SOURCE_DIR}/src/cli/inverse_cli.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/coordinates_options.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/muscle_geometry_tables.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/solve_failure.cpp
  # musco track --verify's forward check.
  ${PROJECT_SOURCE_DIR}/src/cli/solve_verification.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/track_forward_problem.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/verification.cpp
  # musco calibrate's manifest (its setup-file reading) and run.
  ${PROJECT_SOURCE_DIR}/src/cli/calibration_manifest.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/calibration_run.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/setup_file.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/setup_writer.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/did_you_mean.cpp)
target_include_directories(_musco PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_musco PRIVATE CLI11::CLI11 PkgConfig::TOMLPP musco_calibrate musco_verify musco_track musco_solve musco_inverse
  musco_static_optimization musco_io musco_signal musco_model musco_muscle musco_ocp
  musco_transcription musco_nlp musco_common Threads::Threads)
# As for every executable (top-level CMakeLists.txt): libSimTKmath must come before libipopt in
# the module's NEEDED list, so that SimTK::Optimizer reaches its own bundled Ipopt.
target_link_options(_musco PRIVATE LINKER:--push-state,--no-as-needed $<TARGET_FILE:SimTKmath>
  LINKER:--pop-state)
set_target_properties(_musco PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The pure-Python files, copied next to the module at every build.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/musco/*.py)
set(copied)
foreach(source ${python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source})
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(musco_python ALL DEPENDS ${copied} _musco)

if(BUILD_TESTING)
  # pytest under the same interpreter, through ctest (the README's test command). The CLI is
  # passed in for the bit-for-bit comparisons. -p no:cacheprovider: no .pytest_cache in the tree.
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_${test_name} PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MUSCO_EXE=$<TARGET_FILE:musco>;MUSCO_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
