# dynamics: the multibody equations of motion as OCP functions (problem.md §2, the full-dynamics
# path): a Simbody model's accelerations under actuator controls, for problems whose q and u are
# variables. Simbody is reached through model/ (ForwardDynamics); no Simbody header here.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_dynamics ${sources})
target_link_libraries(musco_dynamics PUBLIC musco_ocp musco_model musco_muscle musco_io musco_common
  Threads::Threads)
