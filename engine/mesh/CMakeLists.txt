target_sources(csgeval_engine PRIVATE mesh_checks.cpp)
