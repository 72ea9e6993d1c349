add_library(csgeval_test_arrangement STATIC exact_result.cpp)
target_link_libraries(csgeval_test_arrangement PUBLIC csgeval_engine csgeval_options)

csgeval_add_gtest(arrangement_tests
  SOURCES named_cases_test.cpp cdt_test.cpp determinism_test.cpp recipe_collinear_test.cpp
    box_intersection_test.cpp self_intersections_test.cpp winding_vector_test.cpp coplanar_merge_test.cpp
    cull_tree_test.cpp
  LIBS csgeval_test_arrangement)

# The CGAL Nef oracle: heavy headers, one translation unit.
csgeval_add_gtest(oracle_tests
  SOURCES oracle_test.cpp culling_test.cpp nef_oracle.cpp
  LIBS csgeval_test_arrangement CGAL::CGAL)
