csgeval_add_gtest(parser_test
  SOURCES
    ast_compare_test.cpp
    blanks_test.cpp
    corpus_test.cpp
    errors_test.cpp
    grammar_test.cpp
    locator_test.cpp
    nesting_test.cpp
    number_literal_test.cpp
    string_literal_test.cpp
    to_csg_test.cpp
  LIBS csgeval_parser)

csgeval_add_gtest(cli_test SOURCES cli_test.cpp LIBS csgeval_parser)
target_compile_definitions(cli_test PRIVATE CSGEVAL_CLI_PATH="$<TARGET_FILE:csgeval>")
add_dependencies(cli_test csgeval)
