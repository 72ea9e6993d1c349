# Triangle meshes and their exact checks (closed, degenerate, shells), shared by every stage.
csgeval_stage(mesh SOURCES fresh_pages.cpp mesh_checks.cpp shell_orientation.cpp DEPENDS base kernel PRIVATE CGAL::CGAL TBB::tbb)
