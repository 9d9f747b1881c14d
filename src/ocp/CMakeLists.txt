# Owner of this folder: replace the placeholder with the real target when the first source lands.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_library(musco_ocp ${sources})
  target_link_libraries(musco_ocp PUBLIC musco_common)
else()
  add_library(musco_ocp INTERFACE)
  target_link_libraries(musco_ocp INTERFACE musco_common)
endif()
