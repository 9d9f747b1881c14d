# track: tracking problems with real dynamics (problem.md §2; issue 12's acceptance and the base
# of `musco track`): an inverse case's model, muscles, loads and kinematics as a full-dynamics
# OCP whose coordinates track the kinematics instead of being prescribed.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_track ${sources})
target_link_libraries(musco_track PUBLIC musco_solve musco_inverse musco_dynamics musco_nlp
  musco_transcription musco_ocp musco_model musco_io musco_common)
