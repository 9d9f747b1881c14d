# static_optimization: OpenSim's Static Optimization frame by frame (`musco static-optimization`):
# its kinematics, the per-frame effort problem and its two solvers. Below inverse, whose
# static-optimization initial guess uses the effort solver.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_static_optimization ${sources})
target_link_libraries(musco_static_optimization PUBLIC musco_muscle musco_model musco_io
  musco_common PRIVATE musco_nlp)
# opensim_ipopt_solver.cpp: OpenSim's own per-frame optimizer, SimTK::Optimizer (InteriorPoint,
# the Ipopt bundled in libSimTKmath); dl for the check that its C names are SimTKmath's.
target_link_libraries(musco_static_optimization PRIVATE SimTKmath SimTKcommon ${CMAKE_DL_LIBS})
