# csgeval_base: what every stage shares: places in the model, errors and warnings (the public
# API's types, include/csgeval/diagnostics.hpp), the version.
csgeval_stage(base SOURCES diagnostics.cpp large_stack.cpp version.cpp)
target_compile_definitions(csgeval_base PRIVATE CSGEVAL_VERSION="${PROJECT_VERSION}")
target_include_directories(csgeval_base PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>")
