# The csgeval command line: a thin layer over the library (engine/).
add_library(csgeval_cli STATIC
  cli/command_line.cpp
  cli/native_frontend.cpp
  cli/progress.cpp
  cli/scad_input.cpp
  cli/stats_json.cpp
)
target_link_libraries(csgeval_cli PUBLIC csgeval_options csgeval_parser csgeval_engine csgeval_scad)

add_executable(csgeval csgeval.cpp)
target_link_libraries(csgeval PRIVATE csgeval_options csgeval_cli TBB::tbb)

# meshdiff: DESIGN.md's comparison metrics (library + tool).
add_library(csgeval_meshdiff STATIC meshdiff/metrics.cpp meshdiff/hausdorff.cpp)
target_link_libraries(csgeval_meshdiff PUBLIC csgeval_options csgeval_engine PRIVATE CGAL::CGAL)

add_executable(meshdiff meshdiff.cpp)
target_link_libraries(meshdiff PRIVATE csgeval_options csgeval_meshdiff)
