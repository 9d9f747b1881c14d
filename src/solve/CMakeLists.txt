# solve: a problem file (TOML, docs/solve.md) → an OcpProblem on an OpenSim model with q and u as
# variables (problem.md §2, the full-dynamics path), its solution and its Moco-style table.
# Between dynamics/transcription/nlp and cli; toml++ stays private to the problem-file reader.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_solve ${sources})
target_link_libraries(musco_solve PUBLIC musco_dynamics musco_nlp musco_transcription musco_ocp
  musco_model musco_signal musco_io musco_common PRIVATE PkgConfig::TOMLPP)
