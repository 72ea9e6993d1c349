# The Python module's tests (pytest, with the package built into build/python).
if(CSGEVAL_PYTHON)
  add_test(NAME python_module
    COMMAND ${CSGEVAL_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CSGEVAL_PYTHON_PATH};CSGEVAL=$<TARGET_FILE:csgeval>;CSGEVAL_CORPUS_DIR=${CSGEVAL_CORPUS_DIR}")
endif()
