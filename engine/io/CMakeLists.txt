# Output formats, atomic output files, precision of the written mesh; mesh readers for meshdiff.
csgeval_stage(io
  SOURCES
    exportable.cpp
    format.cpp
    read_mesh.cpp
    output_file.cpp
    representable.cpp
    write_3mf.cpp
    write_polygon.cpp
    write_stl.cpp
    write_text_meshes.cpp
  DEPENDS round
  PRIVATE TBB::tbb)
target_include_directories(csgeval_io PRIVATE ${PC_LIB3MF_INCLUDE_DIRS})
target_link_libraries(csgeval_io PRIVATE ${pkgcfg_lib_PC_LIB3MF_3MF})
