add_library(csgeval_test_arrangement STATIC exact_result.cpp)
target_link_libraries(csgeval_test_arrangement PUBLIC csgeval_engine csgeval_options)

csgeval_add_gtest(arrangement_tests
  SOURCES named_cases_test.cpp cdt_test.cpp determinism_test.cpp recipe_collinear_test.cpp
    box_intersection_test.cpp self_intersections_test.cpp rational_self_intersections.cpp winding_vector_test.cpp
    coplanar_merge_test.cpp cull_tree_test.cpp pair_filter_test.cpp plane_line_test.cpp only_pairs_test.cpp
    vertex_buckets_test.cpp radix_sort_test.cpp block_scan_test.cpp plane_classes_test.cpp
  LIBS csgeval_test_arrangement CGAL::CGAL)

# CGAL Nef over Gmpq (one heavy translation unit), for the oracle tests and the geometry fuzzer.
add_library(csgeval_test_nef STATIC nef_oracle.cpp)
target_link_libraries(csgeval_test_nef PUBLIC csgeval_engine csgeval_options CGAL::CGAL)

csgeval_add_gtest(oracle_tests
  SOURCES oracle_test.cpp culling_test.cpp triangle_cull_test.cpp open_edges_test.cpp
  LIBS csgeval_test_nef csgeval_test_arrangement)
