# The optimal control problem: variables, bounds, per-grid-point functions (calc/calcDiff).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/goals/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/constraints/*.cpp)
add_library(musco_ocp ${sources})
target_link_libraries(musco_ocp PUBLIC musco_common Eigen3::Eigen)
