# Every dependency comes from a Debian 12 package; tools/install-deps.sh installs them all.
# A missing one stops configure with the name of the package to install.

find_package(PkgConfig QUIET)

macro(csgeval_require found_var debian_package what)
  if(NOT ${found_var})
    message(FATAL_ERROR "csgeval needs ${what}: install the Debian package '${debian_package}' "
                        "(or run tools/install-deps.sh)")
  endif()
endmacro()

macro(csgeval_pkg_config prefix module debian_package what)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
  endif()
  csgeval_require(${prefix}_FOUND ${debian_package} "${what}")
endmacro()

# Needed by the parser (and so by the fuzz build).
find_package(Boost 1.74 QUIET)
csgeval_require(Boost_FOUND libboost-dev "Boost (Spirit X3)")

if(CSGEVAL_FUZZ)
  return()
endif()

csgeval_pkg_config(PC_GMP gmp libgmp-dev "GMP")
csgeval_pkg_config(PC_GMPXX gmpxx libgmp-dev "GMP's C++ interface")
csgeval_pkg_config(PC_MPFR mpfr libmpfr-dev "MPFR")

find_package(TBB QUIET CONFIG)
csgeval_require(TBB_FOUND libtbb-dev "oneTBB")

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL QUIET CONFIG)
csgeval_require(CGAL_FOUND libcgal-dev "CGAL")

csgeval_pkg_config(PC_POLYCLIPPING polyclipping libpolyclipping-dev "Clipper 6.4 (libpolyclipping)")

find_package(Freetype QUIET)
csgeval_require(FREETYPE_FOUND libfreetype-dev "FreeType")
csgeval_pkg_config(PC_HARFBUZZ harfbuzz libharfbuzz-dev "HarfBuzz")
find_package(Fontconfig QUIET)
csgeval_require(Fontconfig_FOUND libfontconfig-dev "fontconfig")

csgeval_pkg_config(PC_LIB3MF lib3MF lib3mf-dev "lib3mf")

if(CSGEVAL_BUILD_TESTS)
  find_package(GTest QUIET)
  csgeval_require(GTest_FOUND libgtest-dev "GoogleTest")
endif()
