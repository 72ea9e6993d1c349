include(GoogleTest)

# Where the ThingiCSG corpus lives (read-only); tests that need it skip when it is absent.
set(CSGEVAL_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/thingicsg" CACHE PATH "ThingiCSG corpus")

# csgeval_add_gtest(<name> SOURCES <files...> LIBS <targets...>)
function(csgeval_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE csgeval_options ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CSGEVAL_CORPUS_DIR="${CSGEVAL_CORPUS_DIR}"
    CSGEVAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

foreach(part parser kernel arrangement geometry e2e thingicsg bench)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
