# compare: a solution table against a reference table by Moco's RMS criterion (`musco compare`).
# Tables from io, splines and the criterion from signal; no Simbody headers here.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_compare ${sources})
target_link_libraries(musco_compare PUBLIC musco_io musco_signal
                      PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
