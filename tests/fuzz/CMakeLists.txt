# libFuzzer targets. Configured only with -DCSGEVAL_FUZZ=ON and clang (tools/fuzz-parser.sh does it);
# parser/CMakeLists.txt adds the sanitizers and coverage instrumentation to the parser in that mode.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CSGEVAL_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_executable(parser_fuzz parser_fuzz.cpp)
target_link_libraries(parser_fuzz PRIVATE csgeval_options csgeval_parser)
target_compile_options(parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(parser_fuzz PRIVATE -fsanitize=fuzzer)
