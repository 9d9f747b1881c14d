# Ipopt adapter over a transcribed problem (C++ TNLP API only: platform.md trap 2).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_nlp ${sources})
target_link_libraries(musco_nlp PUBLIC musco_transcription PRIVATE PkgConfig::IPOPT)
