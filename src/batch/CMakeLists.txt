# batch: many musco runs from one manifest (`musco batch`, docs/batch.md): the manifest, the
# jobs' input hashes, child processes of the musco executable scheduled locally, their summary,
# shards and Slurm submission. Orchestration only: it runs commands, it never calls the solvers.
# toml++ stays private (the manifest reader, through solve/toml_table's parser).
find_package(nlohmann_json 3 REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_batch ${sources})
target_link_libraries(musco_batch PUBLIC musco_io musco_common
                      PRIVATE musco_solve PkgConfig::TOMLPP nlohmann_json::nlohmann_json fmt::fmt)
