# Ast -> leaves + one boolean expression (compile.hpp), and the model's evaluation.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

target_sources(csgeval_engine PRIVATE
  color.cpp
  evaluate_model.cpp
  exact_transform.cpp
  pending_transforms.cpp
  expression.cpp
  leaf_mesh.cpp
  program.cpp
  provenance.cpp
  shell_orientation.cpp
  tree_walk.cpp
)
target_link_libraries(csgeval_engine PRIVATE Eigen3::Eigen CGAL::CGAL)
