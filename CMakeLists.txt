cmake_minimum_required(VERSION 3.20)
project(musco VERSION 0.1.0 LANGUAGES CXX)

# C++17, not C++20: Simbody 3.7 headers do not compile under C++20 (docs/platform.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Trap 1: Debian's Simbody was built without NDEBUG and SimTKcommon's State layout changes
# under NDEBUG (segfault in realizeTopology). Strip -DNDEBUG from every configuration and
# get Eigen's speed back with EIGEN_NO_DEBUG instead.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
endforeach()
add_compile_definitions(EIGEN_NO_DEBUG)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(MUSCO_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(MUSCO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 CONFIG REQUIRED COMPONENTS cvodes idas nvecserial)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(pugixml REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Threads REQUIRED)

# libSimTKmath and Debian's libipopt both export Ipopt's C names (CreateIpoptProblem, IpoptSolve,
# …), and the library first in an executable's NEEDED list answers every call to them,
# libSimTKmath's own included. SimTK::Optimizer (static optimization's OpenSim mode,
# src/static_optimization/opensim_ipopt_solver) must reach its bundled Ipopt, so every executable names
# libSimTKmath ahead of its objects and libraries (CMake orders the libraries by their own
# dependencies and puts libipopt first). We use Debian's Ipopt through its C++ API only
# (platform.md trap 2). static_optimization/opensim_ipopt_solver checks the binding at run time.
# --no-as-needed keeps the early entry: Debian's gcc links --as-needed, which would record
# the library only where its first user appears.
set(musco_is_executable "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
add_link_options("$<${musco_is_executable}:LINKER:--push-state,--no-as-needed>"
                 "$<${musco_is_executable}:$<TARGET_FILE:SimTKmath>>"
                 "$<${musco_is_executable}:LINKER:--pop-state>")

# Every library folder is one CMake target (musco_<folder>); lower layers never link higher ones.
set(MUSCO_LAYERS common io signal model muscle ocp dynamics transcription nlp static_optimization
  solve inverse track calibrate verify compare report batch)
foreach(layer ${MUSCO_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
add_subdirectory(src/cli)

# libFuzzer targets (tools/fuzz.sh configures a separate clang build with this on; never part
# of the normal build or its tests).
option(MUSCO_FUZZ "Build the libFuzzer targets of tools/fuzz (clang only)" OFF)
if(MUSCO_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The Python package (python/, docs/python.md): pybind11-dev and Debian's python3.
option(MUSCO_PYTHON "Build the Python package musco into build/python (pybind11)" ON)
if(MUSCO_PYTHON)
  add_subdirectory(python)
endif()
