# The csgeval command line.
add_executable(csgeval csgeval.cpp)
target_link_libraries(csgeval PRIVATE csgeval_options csgeval_parser csgeval_engine)
