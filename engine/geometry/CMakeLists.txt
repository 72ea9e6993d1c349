# OpenSCAD-faithful geometry for every node of the .csg format (see geometry.hpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

csgeval_stage(geometry
  DEPENDS parser frontend mesh
  SOURCES
    arguments.cpp
    boolean_operand.cpp
    clipper_booleans.cpp
    convex_decomposition.cpp
    convexity.cpp
    coplanar_hull.cpp
    cube.cpp
    cylinder.cpp
    degree_trig.cpp
    evaluate_2d.cpp
    evaluate_3d.cpp
    exact_hull_3d.cpp
    extrusion_file.cpp
    font_lookup.cpp
    fragments.cpp
    glyph_outline.cpp
    hull.cpp
    import_dxf.cpp
    import_mesh_formats.cpp
    import_off.cpp
    import_stl.cpp
    import_svg.cpp
    linear_extrude.cpp
    memory_budget.cpp
    minkowski.cpp
    node_support.cpp
    planarity.cpp
    polyhedron.cpp
    polyset.cpp
    quickhull_3d.cpp
    projection.cpp
    quantize.cpp
    rotate_extrude.cpp
    size_estimate.cpp
    sphere.cpp
    square_circle.cpp
    surface.cpp
    surface_png.cpp
    text.cpp
    text_layout.cpp
    transform.cpp
    triangulate.cpp
    unknown_variables.cpp
  PRIVATE CGAL::CGAL PkgConfig::PC_POLYCLIPPING PkgConfig::PC_GMPXX PkgConfig::PC_GMP Eigen3::Eigen)
# text(): fontconfig for lookup, HarfBuzz for shaping, FreeType for outlines (as OpenSCAD 2021.01).
target_link_libraries(csgeval_geometry PRIVATE Freetype::Freetype PkgConfig::PC_HARFBUZZ Fontconfig::Fontconfig)
# lib3MF's pkg-config file asks for -lzip, whose development link is not installed (only
# libzip.so.4); the shared library itself is all that is needed.
target_include_directories(csgeval_geometry PRIVATE ${PC_LIB3MF_INCLUDE_DIRS})
target_link_libraries(csgeval_geometry PRIVATE ${pkgcfg_lib_PC_LIB3MF_3MF})
# surface()'s PNG heightmaps (OpenSCAD 2021.01 decodes them with lodepng; libpng decodes the same
# pixels with its expand/strip-16 transformations).
find_package(PNG QUIET)
csgeval_require(PNG_FOUND libpng-dev "libpng")
target_link_libraries(csgeval_geometry PRIVATE PNG::PNG)
