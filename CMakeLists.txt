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

# Every library folder is one CMake target (musco_<folder>); lower layers never link higher ones.
set(MUSCO_LAYERS common io signal model muscle ocp transcription nlp inverse verify)
foreach(layer ${MUSCO_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
add_subdirectory(src/cli)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
