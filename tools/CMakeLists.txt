# The csgeval command line: a thin layer over the library (engine/).
add_library(csgeval_cli STATIC
  cli/build_info.cpp
  cli/command_line.cpp
  cli/dependencies.cpp
  cli/help_text.cpp
  cli/model_input.cpp
  cli/openscad_messages.cpp
  cli/openscad_outputs.cpp
  cli/progress.cpp
  cli/scad_input.cpp
  cli/stats_json.cpp
  cli/subprocess.cpp
)
target_link_libraries(csgeval_cli PUBLIC csgeval_options csgeval_parser csgeval_engine PRIVATE CGAL::CGAL)

add_executable(csgeval csgeval.cpp)
target_link_libraries(csgeval PRIVATE csgeval_options csgeval_cli TBB::tbb)

# meshdiff: DESIGN.md's comparison metrics (library + tool).
add_library(csgeval_meshdiff STATIC meshdiff/metrics.cpp meshdiff/hausdorff.cpp)
target_link_libraries(csgeval_meshdiff PUBLIC csgeval_options csgeval_engine PRIVATE CGAL::CGAL)

add_executable(meshdiff meshdiff.cpp)
target_link_libraries(meshdiff PRIVATE csgeval_options csgeval_meshdiff)

# `cmake --install build` puts csgeval, meshdiff and the openscad-named wrapper (link it as
# `openscad` in a folder first on PATH: tools/openscad-csgeval's header) into PREFIX/bin.
install(TARGETS csgeval meshdiff RUNTIME DESTINATION bin)
install(PROGRAMS openscad-csgeval DESTINATION bin)
