# End-to-end tests: compile, the model's evaluation against exact values and OpenSCAD, io,
# meshdiff, the csgeval CLI, expected.json, and the ThingiCSG fast subset.
csgeval_add_gtest(e2e_tests
  SOURCES
    support.cpp
    program_test.cpp
    compile_test.cpp
    evaluate_model_test.cpp
  LIBS csgeval_engine csgeval_meshdiff)
