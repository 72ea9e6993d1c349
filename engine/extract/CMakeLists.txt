target_sources(csgeval_engine PRIVATE extract.cpp coplanar_merge.cpp)
