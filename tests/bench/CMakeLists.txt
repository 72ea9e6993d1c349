# Benchmarks: executables run by hand (not ctest tests); each prints its own figures.
add_executable(parser_bench parser_bench.cpp)
target_link_libraries(parser_bench PRIVATE csgeval_options csgeval_parser)
target_compile_definitions(parser_bench PRIVATE CSGEVAL_CORPUS_DIR="${CSGEVAL_CORPUS_DIR}")

add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE csgeval_options csgeval_kernel)

# The arrangement against CGAL's corefinement, in the same run (heavy CGAL headers: one file).
add_executable(arrangement_bench arrangement_bench.cpp)
target_link_libraries(arrangement_bench PRIVATE csgeval_options csgeval_engine CGAL::CGAL)

# The exact 3D hull against CGAL's convex_hull_3, same inputs, same run.
add_executable(hull_bench hull_bench.cpp)
target_link_libraries(hull_bench PRIVATE csgeval_options csgeval_engine CGAL::CGAL)
