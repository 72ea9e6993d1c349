# Placeholder until the parser lands: the AST and diagnostics headers.
add_library(csgeval_parser INTERFACE)
target_link_libraries(csgeval_parser INTERFACE csgeval_options)
