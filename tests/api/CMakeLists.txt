# The public API through its header alone (include/csgeval/), linked as a user links it.
csgeval_add_gtest(api_tests SOURCES api_test.cpp LIBS csgeval_api)
