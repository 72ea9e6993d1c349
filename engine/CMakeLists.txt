# The engine's stages in the pipeline's order (see the top CMakeLists.txt): each folder makes its
# stage with csgeval_stage(), on the one before it.
foreach(part mesh geometry compile arrangement extract round io model)
  add_subdirectory(${part})
endforeach()

# csgeval_engine: every engine stage, for the tools and the tests.
add_library(csgeval_engine INTERFACE)
target_link_libraries(csgeval_engine INTERFACE csgeval_model)
