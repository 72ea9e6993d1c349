# The .scad front end: its pieces, and each language feature against OpenSCAD 2021.01's output.
csgeval_add_gtest(scad_test
  SOURCES
    scad_support.cpp
    feature_test.cpp
  LIBS csgeval_scad)
