# csgeval_parser: `.csg` text <-> Ast. Spirit X3 is confined to grammar.cpp.
csgeval_stage(parser
  SOURCES
    ast_compare.cpp
    blanks.cpp
    grammar.cpp
    identifier.cpp
    locator.cpp
    number_literal.cpp
    parse.cpp
    parse_file.cpp
    string_literal.cpp
    to_csg.cpp
  DEPENDS base
  PUBLIC Boost::headers)

if(CSGEVAL_FUZZ)
  # The fuzz build: coverage instrumentation for libFuzzer, ASan and UBSan (aborting on any report),
  # for the parser and everything linking it.
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(csgeval_parser PUBLIC ${sanitizers} -g -fsanitize=fuzzer-no-link)
  target_link_options(csgeval_parser PUBLIC ${sanitizers})
endif()
