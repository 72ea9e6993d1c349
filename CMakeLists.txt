cmake_minimum_required(VERSION 3.25)
project(csgeval VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CSGEVAL_ASSERTS "Check combinatorial invariants (cheap ones) in every build type" ON)
option(CSGEVAL_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
option(CSGEVAL_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Dependencies)

# Every target includes from the project root: #include "kernel/predicates.hpp".
add_library(csgeval_options INTERFACE)
target_include_directories(csgeval_options INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(csgeval_options INTERFACE -Wall -Wextra)
if(CSGEVAL_ASSERTS)
  target_compile_definitions(csgeval_options INTERFACE CSGEVAL_ASSERTS=1)
endif()

add_subdirectory(parser)
if(CSGEVAL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(kernel)
add_subdirectory(engine)
add_subdirectory(scad)
add_subdirectory(tools)

if(CSGEVAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
