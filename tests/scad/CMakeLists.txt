# The .scad front end: its pieces, and each language feature against OpenSCAD 2021.01's output.
csgeval_add_gtest(scad_test
  SOURCES
    scad_support.cpp
    api_test.cpp
    feature_test.cpp
    parser_robustness_test.cpp
  LIBS csgeval_scad csgeval_engine)
target_sources(scad_test PRIVATE cli_frontend_test.cpp)
target_compile_definitions(scad_test PRIVATE CSGEVAL_CLI_PATH="$<TARGET_FILE:csgeval>")
add_dependencies(scad_test csgeval)

# nef3_to_off: OpenSCAD's exact .nef3 result as OFF, for tools/scad-examples-geometry.py.
add_executable(nef3_to_off nef3_to_off.cpp)
target_link_libraries(nef3_to_off PRIVATE CGAL::CGAL PkgConfig::PC_GMPXX PkgConfig::PC_GMP)

# The issue's example: OpenSCAD's bundled example017 (the tripod, rotated legs in slots) rendered
# from its .scad, against `openscad -o x.nef3` (about 10 s of OpenSCAD). Skipped without openscad.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME scad_example017_geometry
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/scad-examples-geometry.py --only Old/example017
            --build ${PROJECT_BINARY_DIR} --cache ${CMAKE_CURRENT_BINARY_DIR}/examples-reference)
  set_tests_properties(scad_example017_geometry PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Every bundled example (Debian's openscad package) and, when CSGEVAL_SCAD_CORPUS_DIR names the
# extracted ThingiCSG .scad sources (tools/extract-thingicsg-scad.py), every corpus model: the
# .csg text and the messages against openscad's. Skipped without openscad (or the sources).
set(CSGEVAL_SCAD_CORPUS_DIR "" CACHE PATH "ThingiCSG .scad sources (tools/extract-thingicsg-scad.py)")
if(Python3_Interpreter_FOUND)
  add_test(NAME scad_examples_vs_openscad
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/scad-compare-openscad.py --build ${PROJECT_BINARY_DIR})
  set_tests_properties(scad_examples_vs_openscad PROPERTIES SKIP_RETURN_CODE 77)
  if(CSGEVAL_SCAD_CORPUS_DIR)
    add_test(NAME scad_corpus_vs_openscad
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/scad-compare-openscad.py --build ${PROJECT_BINARY_DIR}
              --examples "" --corpus ${CSGEVAL_SCAD_CORPUS_DIR})
    set_tests_properties(scad_corpus_vs_openscad PROPERTIES SKIP_RETURN_CODE 77 LABELS scad_corpus)
  endif()
endif()
