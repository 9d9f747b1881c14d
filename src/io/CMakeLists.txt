# io: tables (.sto/.mot), ExternalLoads, .osim → ModelSpec. No Simbody here.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_io ${sources})
target_link_libraries(musco_io PUBLIC musco_common pugixml::pugixml Eigen3::Eigen)
