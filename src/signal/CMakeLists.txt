# signal: OpenSim-compatible filtering, padding, resampling, GCV splines and Function evaluation.
# Simbody is PRIVATE: only gcvspl_simbody.cpp includes its headers (docs/platform.md, cost per TU).
# From io/ only the header io/model_spec.hpp (FunctionSpec, plain structs) is used; it is reached
# through musco_common's include directory, so musco_io is deliberately not linked: signal then
# builds and tests without pugixml or the table readers.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_signal ${sources})
target_link_libraries(musco_signal PUBLIC musco_common Eigen3::Eigen
                      PRIVATE SimTKsimbody SimTKmath SimTKcommon)
