# The last stage: the csgeval command line (a thin layer over the model's evaluation and io) and
# meshdiff's metrics, each a library beside its program.
file(GLOB cli_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" cli/*.hpp)
csgeval_stage(cli
  SOURCES
    cli/build_info.cpp
    cli/command_line.cpp
    cli/dependencies.cpp
    cli/help_text.cpp
    cli/model_input.cpp
    cli/native_input.cpp
    cli/openscad_outputs.cpp
    cli/progress.cpp
    cli/scad_input.cpp
    cli/stats_json.cpp
  HEADERS ${cli_headers}
  DEPENDS model scad
  PRIVATE CGAL::CGAL)

add_executable(csgeval csgeval.cpp)
target_link_libraries(csgeval PRIVATE csgeval_options csgeval_cli)

# meshdiff: the comparison metrics of docs/ARCHITECTURE.md, "How a result is judged".
file(GLOB meshdiff_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" meshdiff/*.hpp)
csgeval_stage(meshdiff
  SOURCES meshdiff/metrics.cpp meshdiff/hausdorff.cpp
  HEADERS ${meshdiff_headers}
  DEPENDS model
  PRIVATE CGAL::CGAL)

add_executable(meshdiff meshdiff.cpp)
target_link_libraries(meshdiff PRIVATE csgeval_options csgeval_meshdiff csgeval_cli)

