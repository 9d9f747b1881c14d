# report: `musco report`, one self-contained HTML page (inline SVG figures drawn by
# verify/svg_plot, tables of a verification report). No Simbody or SUNDIALS headers here.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_report ${sources})
target_link_libraries(musco_report PUBLIC musco_io musco_nlp
                      PRIVATE musco_verify nlohmann_json::nlohmann_json fmt::fmt)
