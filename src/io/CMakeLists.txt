# Owner of this folder: replace the placeholder with the real target when the first source lands.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_library(musco_io ${sources})
  target_link_libraries(musco_io PUBLIC musco_common)
else()
  add_library(musco_io INTERFACE)
  target_link_libraries(musco_io INTERFACE musco_common)
endif()
