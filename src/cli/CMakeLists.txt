# The musco executable: one file per command, each registering itself (command_registry.hpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(musco ${sources})
target_link_libraries(musco PRIVATE CLI11::CLI11 PkgConfig::TOMLPP
  musco_calibrate musco_track musco_solve musco_inverse musco_static_optimization musco_io musco_signal musco_model musco_muscle musco_ocp musco_transcription musco_nlp
  musco_verify musco_compare musco_report musco_batch musco_common Threads::Threads)
set_target_properties(musco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
