# inverse: the muscle redundancy problem with prescribed kinematics (problem.md §1): the
# per-grid-point data it needs, its OCP functions, the solve and the solution tables. Its
# static-optimization initial guess solves static_optimization's per-frame effort problem.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_inverse ${sources})
target_link_libraries(musco_inverse PUBLIC musco_static_optimization musco_nlp
  musco_transcription musco_dynamics musco_ocp musco_muscle musco_model musco_io musco_common
  Threads::Threads)
