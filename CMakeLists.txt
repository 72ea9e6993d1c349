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
option(CSGEVAL_PYTHON "Build the Python module (python/, needs nanobind)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(Dependencies)
include(Stages)

# Compile options of every target. Includes are from the project root ("kernel/predicates.hpp"),
# but through each stage's own include root (cmake/Stages.cmake): no project-wide include path.
add_library(csgeval_options INTERFACE)
target_compile_options(csgeval_options INTERFACE -Wall -Wextra)
if(CSGEVAL_ASSERTS)
  target_compile_definitions(csgeval_options INTERFACE CSGEVAL_ASSERTS=1)
endif()

# The stages, each a library linking the ones before it (docs/ARCHITECTURE.md, "Stages"):
#   base, kernel, mesh                 what every stage shares (messages, exact numbers, meshes)
#   parser -> frontend                 text -> Ast (.csg parsed; .scad converted)
#   geometry -> compile                Ast -> leaf meshes + one boolean expression
#   arrangement -> extract -> round    the boolean engine (engine/evaluate.hpp)
#   io -> model                        files; a model's whole evaluation
#   scad                               the native .scad front end (on parser and geometry: it
#                                      uses geometry's degree-exact trigonometry and DXF reading)
#   api                                the public API (include/csgeval/), libcsgeval
#   tools                              the csgeval CLI and meshdiff
# A new stage is one csgeval_stage() call in its folder, placed in this order.
add_subdirectory(base)
add_subdirectory(parser)
if(CSGEVAL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(kernel)
add_subdirectory(frontend)
add_subdirectory(engine)
add_subdirectory(scad)
add_subdirectory(api)
add_subdirectory(tools)
if(CSGEVAL_PYTHON)
  add_subdirectory(python)
endif()

# pip install . (scikit-build-core) installs only the Python module.
if(NOT SKBUILD)
  include(Install)
endif()

if(CSGEVAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
