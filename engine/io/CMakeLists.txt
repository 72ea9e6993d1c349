# Output formats, atomic output files, precision of the written mesh; mesh readers for meshdiff.
target_sources(csgeval_engine PRIVATE
  format.cpp
  read_mesh.cpp
  output_file.cpp
  representable.cpp
  write_3mf.cpp
  write_polygon.cpp
  write_stl.cpp
  write_text_meshes.cpp
)
