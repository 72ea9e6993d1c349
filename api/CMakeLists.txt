# csgeval_api: the public API (include/csgeval/) over the model's evaluation, the engine and the
# native .scad front end.
csgeval_stage(api
  SOURCES boolean.cpp conversions.cpp evaluate.cpp result.cpp scad_source.cpp
  DEPENDS model scad)

# The installed library, libcsgeval.so and libcsgeval.a: the objects of every stage up to this one
# (the stages' own archives stay internal). The shared one exports only the public API
# (csgeval.map); both need the system libraries the stages link.
get_property(csgeval_stage_libraries GLOBAL PROPERTY CSGEVAL_STAGE_OBJECT_LIBRARIES)
set(csgeval_objects "")
foreach(lib IN LISTS csgeval_stage_libraries)
  list(APPEND csgeval_objects "$<TARGET_OBJECTS:${lib}>")
endforeach()

add_library(csgeval_library SHARED ${csgeval_objects})
add_library(csgeval_static STATIC ${csgeval_objects})
foreach(t csgeval_library csgeval_static)
  target_include_directories(${t} INTERFACE
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_compile_features(${t} INTERFACE cxx_std_20)
endforeach()
# The system libraries, through the stages' own link interfaces (their objects are in already).
target_link_libraries(csgeval_library PRIVATE csgeval_api)
target_link_options(csgeval_library PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/csgeval.map"
                    -Wl,--no-undefined)
set_target_properties(csgeval_library PROPERTIES OUTPUT_NAME csgeval EXPORT_NAME csgeval
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csgeval.map")
# What a program linking libcsgeval.a needs besides it (also in the pkg-config file's Libs.private).
set(CSGEVAL_STATIC_LIBS gmpxx gmp mpfr tbb polyclipping freetype harfbuzz fontconfig 3MF png
    CACHE INTERNAL "the system libraries libcsgeval.a needs")
find_package(Threads REQUIRED)
target_link_libraries(csgeval_static INTERFACE ${CSGEVAL_STATIC_LIBS} Threads::Threads)
set_target_properties(csgeval_static PROPERTIES OUTPUT_NAME csgeval)
add_library(csgeval::csgeval ALIAS csgeval_library)
add_library(csgeval::csgeval_static ALIAS csgeval_static)
