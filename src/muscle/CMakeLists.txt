# muscle: DeGrooteFregly2016 curves, muscle at a grid point, activation dynamics, conversion of
# OpenSim muscles (MuscleSpec from io/model_spec.hpp). No Simbody here.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_muscle ${sources})
target_link_libraries(musco_muscle PUBLIC musco_common musco_io Eigen3::Eigen)
