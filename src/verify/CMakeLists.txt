# verify: forward replay of a solution with SUNDIALS (problem.md §3). The only folder that
# includes SUNDIALS, and its own SHARED library (platform.md trap 2): libSimTKmath exports an
# old bundled SUNDIALS under the same C names, so SUNDIALS is linked statically into this
# library, every archive's symbols are hidden (--exclude-libs,ALL, hidden visibility) and only
# the functions and classes marked MUSCO_VERIFY_API (verify_export.hpp) are exported. No public
# header of this folder includes a SUNDIALS header.
find_package(nlohmann_json 3 REQUIRED)
foreach(target cvodes_static idas_static nvecserial_static sunmatrixdense_static
               sunlinsoldense_static)
  if(NOT TARGET SUNDIALS::${target})
    message(FATAL_ERROR "musco_verify needs SUNDIALS::${target} (libsundials-dev 6.4)")
  endif()
endforeach()

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musco_verify SHARED ${sources})
# The forward simulation takes a plain ForwardProblem (forward_problem.hpp); inverse and solve
# are linked for their two builders of it (inverse_forward_problem, solve_forward_problem) and
# for the muscle replay of inverse solutions.
target_link_libraries(musco_verify
  PUBLIC musco_inverse
  PRIVATE musco_solve SUNDIALS::cvodes_static SUNDIALS::idas_static SUNDIALS::nvecserial_static
          SUNDIALS::sunmatrixdense_static SUNDIALS::sunlinsoldense_static
          nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(musco_verify PRIVATE MUSCO_BUILDING_VERIFY)
set_target_properties(musco_verify PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(musco_verify PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
