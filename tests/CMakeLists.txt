include(GoogleTest)

# Tests are no stage: they include any header, from the project root.
include_directories("${PROJECT_SOURCE_DIR}")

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

foreach(part parser scad kernel arrangement geometry geometry_fuzz e2e api install python thingicsg bench)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

# The ASan+UBSan build (build-asan/) and the suite run on it (tools/sanitize.sh: a fresh build and
# a slow suite, see README.md): only with `ctest -C sanitize -L sanitize`.
add_test(NAME sanitize CONFIGURATIONS sanitize COMMAND "${PROJECT_SOURCE_DIR}/tools/sanitize.sh")
set_tests_properties(sanitize PROPERTIES TIMEOUT 14400 LABELS sanitize)
