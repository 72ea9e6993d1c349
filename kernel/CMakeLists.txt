# csgeval_kernel: exact numbers, filtered predicates, exact constructions. Nothing about meshes.
csgeval_stage(kernel
  SOURCES
    big_float.cpp
    exact_point.cpp
    predicates.cpp
    constructions.cpp
    nearest_construction.cpp
  PUBLIC PkgConfig::PC_GMPXX PkgConfig::PC_GMP
  PRIVATE PkgConfig::PC_MPFR)
# Predicates rely on IEEE round-to-nearest arithmetic exactly as written: no contraction to FMA.
target_compile_options(csgeval_kernel PUBLIC -ffp-contract=off)
