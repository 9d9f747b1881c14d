# libFuzzer targets, one per reader (tests/fuzz/fuzz_targets.hpp). Configured only with
# -DMUSCO_FUZZ=ON by tools/fuzz.sh, which compiles everything with clang and
# -fsanitize=fuzzer-no-link,address,undefined; the targets link libFuzzer's main.
set(MUSCO_FUZZ_TARGETS table external_loads osim_model force_set setup_file)
foreach(target ${MUSCO_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_main.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_targets.cpp
                                ${PROJECT_SOURCE_DIR}/src/cli/setup_file.cpp
                                ${PROJECT_SOURCE_DIR}/src/cli/did_you_mean.cpp
                                ${PROJECT_SOURCE_DIR}/src/cli/argument_checks.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE MUSCO_FUZZ_TARGET="${target}")
  # setup_file.cpp reads TOML through solve/toml_table (musco_solve).
  target_link_libraries(fuzz_${target} PRIVATE musco_solve musco_model musco_io PkgConfig::TOMLPP)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
