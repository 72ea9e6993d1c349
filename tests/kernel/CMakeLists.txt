csgeval_add_gtest(kernel_tests
  SOURCES big_float_test.cpp predicates_test.cpp constructions_test.cpp perturbed_incircle_test.cpp
    nearest_construction_test.cpp plane_side_test.cpp
  LIBS csgeval_kernel)
