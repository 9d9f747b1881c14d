# inverse: the muscle redundancy problem with prescribed kinematics (problem.md §1): the
# per-grid-point data it needs, its OCP functions, the solve and the solution tables.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_inverse ${sources})
target_link_libraries(musco_inverse PUBLIC musco_nlp musco_transcription musco_dynamics musco_ocp musco_muscle
  musco_model musco_io musco_common Threads::Threads)
# so_ipopt_solver.cpp: OpenSim's own per-frame optimizer, SimTK::Optimizer (InteriorPoint, the
# Ipopt bundled in libSimTKmath); dl for the check that its C names are SimTKmath's.
target_link_libraries(musco_inverse PRIVATE SimTKmath SimTKcommon ${CMAKE_DL_LIBS})
