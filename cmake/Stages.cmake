# One static library per stage of the pipeline (docs/ARCHITECTURE.md, "Stages"), linked in the
# stage order, so that a stage cannot include a later stage's header: there is no project-wide
# include path. Each stage's headers are reachable only through its own include root,
# build/stage_headers/<stage>/ (symbolic links at their repository paths, so that every include
# stays "engine/geometry/context.hpp"), which only the stage and the targets linking it see. An
# upward include is a "No such file or directory" error at compile time.
#
#   csgeval_stage(<name> [SOURCES <files...>] [HEADERS <extra headers...>] [DEPENDS <stages...>]
#                 [PUBLIC <targets...>] [PRIVATE <targets...>])
#
# makes the library csgeval_<name> from SOURCES (none: a header-only stage) in the calling
# folder. Its headers are the folder's *.hpp plus HEADERS (paths relative to the folder). DEPENDS
# names the earlier stages it builds on (each must already exist: a stage cannot depend on a
# later one); PUBLIC and PRIVATE are other link dependencies. Every stage is compiled as
# position-independent code: the installed shared library is made of the same objects.
set(CSGEVAL_STAGE_HEADERS "${PROJECT_BINARY_DIR}/stage_headers")

function(csgeval_stage name)
  cmake_parse_arguments(S "" "" "SOURCES;HEADERS;DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  set(target csgeval_${name})
  set(stage_deps "")
  foreach(dep IN LISTS S_DEPENDS)
    if(NOT TARGET csgeval_${dep})
      message(FATAL_ERROR "stage '${name}' depends on '${dep}', which is not an earlier stage")
    endif()
    list(APPEND stage_deps csgeval_${dep})
  endforeach()

  set(root "${CSGEVAL_STAGE_HEADERS}/${name}")
  file(GLOB headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp")
  foreach(h IN LISTS S_HEADERS)
    get_filename_component(h "${h}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND headers "${h}")
  endforeach()
  foreach(h IN LISTS headers)
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}" "${h}")
    get_filename_component(dir "${root}/${rel}" DIRECTORY)
    file(MAKE_DIRECTORY "${dir}")
    file(CREATE_LINK "${h}" "${root}/${rel}" SYMBOLIC)
  endforeach()

  if(S_SOURCES)
    add_library(${target} STATIC ${S_SOURCES})
    set(scope PUBLIC)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set_property(GLOBAL APPEND PROPERTY CSGEVAL_STAGE_OBJECT_LIBRARIES ${target})
    target_link_libraries(${target} PRIVATE ${S_PRIVATE})
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
    if(S_PRIVATE)
      message(FATAL_ERROR "stage '${name}' has no sources: PRIVATE dependencies make no sense")
    endif()
  endif()
  target_include_directories(${target} ${scope} "$<BUILD_INTERFACE:${root}>")
  target_link_libraries(${target} ${scope} csgeval_options ${stage_deps} ${S_PUBLIC})
  set_property(GLOBAL APPEND PROPERTY CSGEVAL_STAGES ${name})
endfunction()
