# csgeval_frontend: the model's text -> Ast. A .csg goes to the parser; a .scad is converted by
# openscad (openscad_conversion.hpp). The native .scad front end (scad/) is the stage before.
csgeval_stage(frontend
  SOURCES openscad_conversion.cpp openscad_messages.cpp subprocess.cpp
  DEPENDS parser)
