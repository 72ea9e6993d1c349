# The ThingiCSG runner's own tests (thingicsg/): Python unittest programs; exit 77 = skipped.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()

set(THINGICSG_TEST_ARGS --corpus ${CSGEVAL_CORPUS_DIR} --csgeval $<TARGET_FILE:csgeval> --meshdiff $<TARGET_FILE:meshdiff>)
# The fast subset's report (tests/e2e's thingicsg_fast), reused as the local baseline.
set(THINGICSG_FAST_REPORT ${PROJECT_BINARY_DIR}/tests/e2e/thingicsg-fast)

add_test(NAME thingicsg_gate
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gate_test.py ${THINGICSG_TEST_ARGS})
set_tests_properties(thingicsg_gate PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS corpus)

# The whole corpus (hours on 2 cores): only with `ctest -C full -L full` (CONFIGURATIONS keeps it
# out of a plain `ctest`, and so out of CI).
add_test(NAME thingicsg_all CONFIGURATIONS full
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/thingicsg/run --subset all --jobs 2 --timeout 120
          --corpus ${CSGEVAL_CORPUS_DIR} --report ${CMAKE_CURRENT_BINARY_DIR}/thingicsg-all
          --csgeval $<TARGET_FILE:csgeval> --meshdiff $<TARGET_FILE:meshdiff>)
set_tests_properties(thingicsg_all PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 43200 LABELS "corpus;full")

# report.html of the fast subset's run in headless Chromium (and a screenshot with --screenshot).
add_test(NAME thingicsg_report_page
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_page_test.py --baseline ${THINGICSG_FAST_REPORT})
set_tests_properties(thingicsg_report_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS corpus
  FIXTURES_REQUIRED thingicsg_fast_report)

# The fast subset through a Dask LocalCluster (2 worker processes on loopback), one worker killed
# mid-model: the same report as the local run.
add_test(NAME thingicsg_dask
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dask_test.py ${THINGICSG_TEST_ARGS} --baseline ${THINGICSG_FAST_REPORT})
set_tests_properties(thingicsg_dask PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS corpus
  FIXTURES_REQUIRED thingicsg_fast_report)

# --library: a folder of models, references by openscad (cached), crashes recorded, locally and on Dask.
add_test(NAME thingicsg_library
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/library_test.py ${THINGICSG_TEST_ARGS})
set_tests_properties(thingicsg_library PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
