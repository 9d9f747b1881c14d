# One test executable per area: tests/<area>/*.cpp -> test_<area>.
# Tests read sample data from the project's own data/ and models/ (never ../shared).
function(musco_add_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${area} ${sources})
  target_link_libraries(test_${area} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${area} PRIVATE
    MUSCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MUSCO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(test_${area} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS ${area} DISCOVERY_TIMEOUT 60)
endfunction()

musco_add_test_area(common musco_common)
musco_add_test_area(io musco_io)
musco_add_test_area(signal musco_signal)
musco_add_test_area(model musco_model musco_io musco_signal)
musco_add_test_area(muscle musco_muscle)
musco_add_test_area(ocp musco_ocp musco_dynamics musco_model musco_io)
musco_add_test_area(transcription musco_transcription musco_nlp musco_ocp)
musco_add_test_area(nlp musco_nlp)
musco_add_test_area(dynamics musco_dynamics musco_transcription musco_nlp musco_ocp musco_model)
musco_add_test_area(static_optimization musco_static_optimization)
musco_add_test_area(inverse musco_inverse)
musco_add_test_area(track musco_track)
if(TARGET test_track)
  target_compile_definitions(test_track PRIVATE MUSCO_EXE="$<TARGET_FILE:musco>")
  add_dependencies(test_track musco)
endif()
musco_add_test_area(verify musco_verify SimTKsimbody)
musco_add_test_area(compare musco_compare)

# Fuzz regressions: every input a fuzz target once failed on, through the same target bodies
# (tests/fuzz/fuzz_targets.cpp, which also reads setup files with the command line's code).
# setup_file.cpp reads TOML through solve/toml_table (musco_solve).
musco_add_test_area(fuzz musco_solve musco_model musco_io PkgConfig::TOMLPP)
if(TARGET test_fuzz)
  target_sources(test_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/setup_file.cpp
                                   ${PROJECT_SOURCE_DIR}/src/cli/did_you_mean.cpp
                                   ${PROJECT_SOURCE_DIR}/src/cli/argument_checks.cpp)
endif()

# Command-line tests drive the built executable (tests/cli/*.cmake scripts or a gtest that
# spawns it): they check exit codes, messages and that no partial output is left behind.
musco_add_test_area(cli musco_io musco_signal)
if(TARGET test_cli)
  target_compile_definitions(test_cli PRIVATE MUSCO_EXE="$<TARGET_FILE:musco>")
  add_dependencies(test_cli musco)
endif()

# `musco solve`: problem files run through the executable, compared with the library.
musco_add_test_area(solve musco_solve)
if(TARGET test_solve)
  target_compile_definitions(test_solve PRIVATE MUSCO_EXE="$<TARGET_FILE:musco>")
  add_dependencies(test_solve musco)
endif()

# `musco batch`: manifests run through the executable (each job a child process of it).
musco_add_test_area(batch musco_batch musco_io)
if(TARGET test_batch)
  target_compile_definitions(test_batch PRIVATE MUSCO_EXE="$<TARGET_FILE:musco>")
  add_dependencies(test_batch musco)
endif()
# A real Slurm (slurm-wlm, munge) as a one-node cluster on localhost, started and stopped by the
# test as root: a job array over the bundled trials against a local batch.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME batch.slurm_array
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_array_test.py
            --musco $<TARGET_FILE:musco> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(batch.slurm_array PROPERTIES LABELS batch TIMEOUT 400)
endif()

# The docs cannot rot: every ```sh and ```python block of README.md and docs/*.md is run, one
# ctest test per page, each page in a scratch folder of its own (tools/check_doc_commands.py).
file(GLOB doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(page ${doc_pages})
  file(READ ${page} page_text)
  if(NOT page_text MATCHES "\n```(sh|python)")
    continue()
  endif()
  file(RELATIVE_PATH page_name ${PROJECT_SOURCE_DIR} ${page})
  string(REGEX REPLACE "^docs/|[.]md$" "" page_name ${page_name})
  add_test(NAME docs.${page_name}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_doc_commands.py
            --root ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} ${page})
  set_tests_properties(docs.${page_name} PROPERTIES LABELS docs TIMEOUT 900)
endforeach()

# `musco calibrate`: the multi-trial parameter estimation (library and executable).
musco_add_test_area(calibrate musco_calibrate)
if(TARGET test_calibrate)
  target_compile_definitions(test_calibrate PRIVATE MUSCO_EXE="$<TARGET_FILE:musco>")
  add_dependencies(test_calibrate musco)
endif()
