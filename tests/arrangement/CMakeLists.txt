csgeval_add_gtest(arrangement_tests
  SOURCES named_cases_test.cpp exact_result.cpp
  LIBS csgeval_engine)
