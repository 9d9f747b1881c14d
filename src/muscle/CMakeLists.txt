# Owner of this folder: replace the placeholder with the real target when the first source lands.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_library(musco_muscle ${sources})
  target_link_libraries(musco_muscle PUBLIC musco_common)
else()
  add_library(musco_muscle INTERFACE)
  target_link_libraries(musco_muscle INTERFACE musco_common)
endif()
