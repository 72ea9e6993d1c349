# End-to-end tests: compile, the model's evaluation against exact values and OpenSCAD, io,
# meshdiff, the csgeval CLI, expected.json, and the ThingiCSG fast subset.
csgeval_add_gtest(e2e_tests
  SOURCES
    support.cpp
    program_test.cpp
    same_solid_test.cpp
    compile_test.cpp
    evaluate_model_test.cpp
    io_test.cpp
    meshdiff_test.cpp
    nested_jobs_test.cpp
    mesh_checks_test.cpp
  LIBS csgeval_engine csgeval_meshdiff)
target_sources(e2e_tests PRIVATE cli_test.cpp cli_openscad_test.cpp soft_failures_test.cpp resource_limits_test.cpp)
target_compile_definitions(e2e_tests PRIVATE CSGEVAL_CLI_PATH="$<TARGET_FILE:csgeval>")
add_dependencies(e2e_tests csgeval)
target_sources(e2e_tests PRIVATE expected_test.cpp)

# The ThingiCSG fast subset (models whose OpenSCAD reference took <= 2 s): every model at or above
# its status in thingicsg/expected.json, every written file a valid solid. Skipped (exit 77) when
# the corpus is absent.
# Debian's python3 (tools/install-deps.sh installs it), not another one that is first on PATH: what
# the tests run is what a fresh machine has (tools/check-deps.py checks it).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME thingicsg_fast
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/thingicsg/run --subset fast --jobs 2 --timeout 120
            --corpus ${CSGEVAL_CORPUS_DIR} --report ${CMAKE_CURRENT_BINARY_DIR}/thingicsg-fast
            --csgeval $<TARGET_FILE:csgeval> --meshdiff $<TARGET_FILE:meshdiff>)
  # The same models written as binary STL: float32 coordinates, still valid solids that match.
  add_test(NAME thingicsg_fast_binstl
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/thingicsg/run --subset fast --jobs 2 --timeout 120 --format binstl --no-images
            --corpus ${CSGEVAL_CORPUS_DIR} --report ${CMAKE_CURRENT_BINARY_DIR}/thingicsg-fast-binstl
            --csgeval $<TARGET_FILE:csgeval> --meshdiff $<TARGET_FILE:meshdiff>)
  set_tests_properties(thingicsg_fast thingicsg_fast_binstl PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS corpus)
  # Its report (report.json, report.html) is the baseline of tests/thingicsg's Dask and page tests.
  set_tests_properties(thingicsg_fast PROPERTIES FIXTURES_SETUP thingicsg_fast_report)
endif()

# A Makefile project built with openscad and with tools/openscad-csgeval as `openscad`: the same
# files, geometry, dependency files, and make sees them up to date.
add_test(NAME make_project_with_wrapper
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_project_test.sh $<TARGET_FILE:meshdiff> ${PROJECT_SOURCE_DIR})
set_tests_properties(make_project_with_wrapper PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "CSGEVAL=$<TARGET_FILE:csgeval>")
