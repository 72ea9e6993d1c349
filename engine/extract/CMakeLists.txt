csgeval_stage(extract SOURCES extract.cpp coplanar_merge.cpp boolean_functions.cpp DEPENDS arrangement)
