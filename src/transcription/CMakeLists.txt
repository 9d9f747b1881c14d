# Direct-collocation transcriptions of an ocp::OcpProblem into a sparse NLP.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_transcription ${sources})
target_link_libraries(musco_transcription PUBLIC musco_ocp)
