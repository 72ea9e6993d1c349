csgeval_stage(arrangement
  SOURCES
    soup.cpp
    point_key.cpp
    lazy_point.cpp
    recipe_collinear.cpp
    box_intersection.cpp
    triangle_intersection.cpp
    planar_oracle.cpp
    triangle_remesh.cpp
    corefine.cpp
    face_merge.cpp
    edge_fans.cpp
    patches.cpp
    radial_sort.cpp
    nesting.cpp
    cells.cpp
    arrangement.cpp
  DEPENDS compile
  PUBLIC TBB::tbb)
