cmake_minimum_required(VERSION 3.18)
project(c2g2 VERSION 0.1.0 LANGUAGES C CXX)

# C2G2 co-speech gesture SDK. sdk/ is the library (libtorch private to it),
# tools/ the command line, plugin/ and viewer/ build on the library's API.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(C2G2_BUILD_TESTS "Build the test suite" ON)
option(C2G2_BUILD_BENCH "Build the benchmarks" ON)
option(C2G2_BUILD_PLUGIN "Build plugin/ (retargeting, glTF/BVH export)" ON)
option(C2G2_BUILD_VIEWER "Build viewer/ (needs the plugin)" ON)
# A build of its own (docs/fuzzing.md): only fuzz/'s libFuzzer harnesses and
# the torch-free readers they drive, instrumented; needs clang.
option(C2G2_BUILD_FUZZERS "Build only the libFuzzer harnesses (fuzz/, clang)" OFF)
set(C2G2_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/golden" CACHE PATH
    "Official-implementation reference tensors (tests skip when absent)")
set(C2G2_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Third-party characters, speech and mocap read by tests (never copied)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(C2G2_BUILD_FUZZERS)
  add_subdirectory(fuzz)
  return()
endif()
include(C2g2Dependencies)
include(C2g2Sanitizers)

add_subdirectory(sdk)
if(C2G2_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
add_subdirectory(tools)
if(C2G2_BUILD_PLUGIN AND C2G2_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
if(C2G2_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(C2G2_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
