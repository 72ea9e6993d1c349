# Geometry tests: every node against the real openscad (on PATH), bad input, corpus meshing.
csgeval_add_gtest(geometry_tests
  SOURCES
    reference.cpp
    primitives_vs_openscad_test.cpp
  LIBS csgeval_engine CGAL::CGAL PkgConfig::PC_GMPXX PkgConfig::PC_GMP)
