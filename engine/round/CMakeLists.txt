target_sources(csgeval_engine PRIVATE round.cpp self_intersections.cpp)
