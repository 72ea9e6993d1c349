# The geometry fuzzer (random CSG trees against CGAL Nef): its seeded run is a ctest; the long
# run is tools/fuzz-geometry.sh.
csgeval_add_gtest(geometry_fuzz_tests
  SOURCES geometry_fuzz_test.cpp random_tree.cpp check_case.cpp
  LIBS csgeval_test_nef csgeval_test_arrangement csgeval_meshdiff csgeval_parser)
