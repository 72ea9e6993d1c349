# Ast -> leaves + one boolean expression (compile.hpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

csgeval_stage(compile
  SOURCES
    color.cpp
    exact_transform.cpp
    pending_transforms.cpp
    expression.cpp
    leaf_mesh.cpp
    program.cpp
    provenance.cpp
    same_boolean.cpp
    same_solid.cpp
    nested_jobs.cpp
    tree_walk.cpp
  DEPENDS geometry
  PRIVATE Eigen3::Eigen CGAL::CGAL TBB::tbb)
