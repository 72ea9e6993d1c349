# The Python module csgeval (python/csgeval/__init__.py over the nanobind extension _csgeval, on
# the public API). `pip install .` builds it through scikit-build-core (pyproject.toml); a normal
# build puts the package into build/python/ for tests/python. Debian's python3 by default (what
# tools/install-deps.sh gives nanobind to).
if(NOT Python_EXECUTABLE AND NOT SKBUILD AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_missing)
if(nanobind_missing)
  message(FATAL_ERROR "csgeval's Python module needs nanobind for ${Python_EXECUTABLE}: run tools/install-deps.sh "
                      "(or configure with -DCSGEVAL_PYTHON=OFF)")
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_csgeval NB_STATIC module.cpp)
target_link_libraries(_csgeval PRIVATE csgeval_options csgeval_api)
set(package_dir "${PROJECT_BINARY_DIR}/python/csgeval")
set_target_properties(_csgeval PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
configure_file(csgeval/__init__.py "${package_dir}/__init__.py" COPYONLY)
set(CSGEVAL_PYTHON_PATH "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "where the built Python package is")
set(CSGEVAL_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "the Python it is built for")

# Into the wheel only (not into cmake --install's prefix nor the .deb).
if(SKBUILD)
  install(TARGETS _csgeval LIBRARY DESTINATION csgeval COMPONENT python)
  install(FILES csgeval/__init__.py DESTINATION csgeval COMPONENT python)
endif()
