# calibrate: muscle-parameter estimation across trials (issue 17, docs/calibrate.md): several
# inverse cases of one subject side by side in one OCP whose shared parameters are the muscles'
# optimal fiber length and tendon slack length scale factors and tendon stiffness.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_calibrate ${sources})
target_link_libraries(musco_calibrate PUBLIC musco_inverse musco_nlp musco_transcription
  musco_ocp musco_muscle musco_io musco_common)
