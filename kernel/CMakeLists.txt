# csgeval_kernel: exact numbers, filtered predicates, exact constructions. Nothing about meshes.
add_library(csgeval_kernel STATIC
  big_float.cpp
  exact_point.cpp
  predicates.cpp
  constructions.cpp
  nearest_construction.cpp)
target_link_libraries(csgeval_kernel PUBLIC csgeval_options PkgConfig::PC_GMPXX PkgConfig::PC_GMP
                      PRIVATE PkgConfig::PC_MPFR)
# Predicates rely on IEEE round-to-nearest arithmetic exactly as written: no contraction to FMA.
target_compile_options(csgeval_kernel PUBLIC -ffp-contract=off)
