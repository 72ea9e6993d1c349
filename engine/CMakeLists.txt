# csgeval_engine: everything above the kernel. Each sub-folder adds its sources with
# target_sources(csgeval_engine PRIVATE ...) in its own CMakeLists.txt.
add_library(csgeval_engine STATIC version.cpp evaluate.cpp)
target_compile_definitions(csgeval_engine PRIVATE CSGEVAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(csgeval_engine PUBLIC csgeval_options csgeval_parser csgeval_kernel TBB::tbb)

foreach(part mesh geometry compile arrangement extract round io)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
