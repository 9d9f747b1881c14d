# Ipopt adapter over a transcribed problem (C++ TNLP API only: platform.md trap 2).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_nlp ${sources})
# SCOTCH (MUMPS's ordering library, libscotch-dev) only to reset its random generator:
# deterministic_ordering.hpp.
find_library(SCOTCH_LIBRARY scotch REQUIRED)
target_link_libraries(musco_nlp PUBLIC musco_transcription PRIVATE PkgConfig::IPOPT ${SCOTCH_LIBRARY})
