# Geometry tests: every node against the real openscad (on PATH), bad input, imports.
csgeval_add_gtest(geometry_tests
  SOURCES
    reference.cpp
    nef_faces.cpp
    primitives_vs_openscad_test.cpp
    extrusions_2d_vs_openscad_test.cpp
    imports_vs_openscad_test.cpp
    import_stl_test.cpp
    bad_input_test.cpp
    operations_test.cpp
    exact_hull_vs_cgal_test.cpp
  LIBS csgeval_engine CGAL::CGAL PkgConfig::PC_GMPXX PkgConfig::PC_GMP)

# Benchmark, not a test: meshing time of every corpus leaf, against the Manifold peer.
add_executable(bench_meshing bench_meshing.cpp)
target_link_libraries(bench_meshing PRIVATE csgeval_options csgeval_engine)
target_compile_definitions(bench_meshing PRIVATE
  CSGEVAL_CORPUS_DIR="${CSGEVAL_CORPUS_DIR}"
  CSGEVAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# text(): fonts, layout and outlines against the real openscad, and the lookup/parameter rules.
csgeval_add_gtest(text_tests
  SOURCES
    reference.cpp
    nef_faces.cpp
    text_vs_openscad_test.cpp
    text_corpus_test.cpp
    text_test.cpp
  LIBS csgeval_engine CGAL::CGAL PkgConfig::PC_GMPXX PkgConfig::PC_GMP)
