# model: ModelSpec → Simbody system (joints, couplers, gravity), inverse dynamics, body
# kinematics for muscle paths, external loads and prescribed kinematics. Simbody stays PRIVATE:
# no public header of this folder includes it (see CONTRIBUTING.md, platform.md trap 1).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_model ${sources})
target_link_libraries(musco_model
  PUBLIC musco_io musco_signal musco_common Eigen3::Eigen
  PRIVATE SimTKsimbody SimTKmath SimTKcommon)
