# Benchmarks: executables run by hand (not ctest tests); each prints its own figures.
add_executable(parser_bench parser_bench.cpp)
target_link_libraries(parser_bench PRIVATE csgeval_options csgeval_parser)
target_compile_definitions(parser_bench PRIVATE CSGEVAL_CORPUS_DIR="${CSGEVAL_CORPUS_DIR}")
