# `cmake --install build --prefix P`: the programs, the library (shared and static), its headers,
# a CMake package (find_package(csgeval) -> csgeval::csgeval, csgeval::csgeval_static), a
# pkg-config file (csgeval, and `--static` for the archive), the man page made from
# `csgeval --help`. CPack makes the Debian package of the same files (`cpack` in the build folder).
include(CMakePackageConfigHelpers)

install(TARGETS csgeval meshdiff RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The openscad-named wrapper: link it as `openscad` in a folder first on PATH (its header).
install(PROGRAMS tools/openscad-csgeval DESTINATION ${CMAKE_INSTALL_BINDIR})

install(TARGETS csgeval_library csgeval_static EXPORT csgevalTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/csgeval/csgeval.hpp include/csgeval/diagnostics.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/csgeval)

set(CSGEVAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/csgeval)
install(EXPORT csgevalTargets NAMESPACE csgeval:: DESTINATION ${CSGEVAL_CMAKE_DIR})
configure_package_config_file(cmake/templates/csgevalConfig.cmake.in
  "${PROJECT_BINARY_DIR}/csgevalConfig.cmake" INSTALL_DESTINATION ${CSGEVAL_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/csgevalConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/csgevalConfig.cmake" "${PROJECT_BINARY_DIR}/csgevalConfigVersion.cmake"
        DESTINATION ${CSGEVAL_CMAKE_DIR})

list(JOIN CSGEVAL_STATIC_LIBS " -l" CSGEVAL_PC_LIBS_PRIVATE)
set(CSGEVAL_PC_LIBS_PRIVATE "-l${CSGEVAL_PC_LIBS_PRIVATE}")
# Relocatable: the prefix is found from the .pc file's own folder (pkg-config's pcfiledir).
file(RELATIVE_PATH CSGEVAL_PC_PREFIX_FROM_PCDIR "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/templates/csgeval.pc.in "${PROJECT_BINARY_DIR}/csgeval.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/csgeval.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# csgeval(1) from `csgeval --help` and `--version` (help2man).
find_program(HELP2MAN help2man)
csgeval_require(HELP2MAN help2man "help2man (the man page)")
add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/csgeval.1"
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
          --name "exact, OpenSCAD-compatible CSG evaluation" --output "${PROJECT_BINARY_DIR}/csgeval.1"
          $<TARGET_FILE:csgeval>
  DEPENDS csgeval VERBATIM)
add_custom_target(csgeval_man ALL DEPENDS "${PROJECT_BINARY_DIR}/csgeval.1")
install(FILES "${PROJECT_BINARY_DIR}/csgeval.1" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The Debian package: `cpack` in the build folder makes csgeval_VERSION_ARCH.deb, installable with
# `apt-get install ./csgeval_*.deb` on Debian 12 (its library dependencies found by
# dpkg-shlibdeps; openscad and the default font recommended: --frontend=openscad and text()).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME csgeval)
set(CPACK_PACKAGE_VENDOR "csgeval")
set(CPACK_PACKAGE_CONTACT "csgeval maintainers <maintainers@csgeval.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "exact, OpenSCAD-compatible CSG evaluation engine")
set(CPACK_PACKAGE_DESCRIPTION "csgeval renders OpenSCAD models (.scad, by its own interpreter of the\nlanguage, and .csg) to exact, always closed solids without self-intersections;\nthe C++ library libcsgeval and its headers, CMake package and pkg-config file\nare included.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libcsgeval.so.0: a shlibs file and the ldconfig trigger, as a Debian library package has.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openscad, fonts-liberation2")
set(CPACK_STRIP_FILES ON)
include(CPack)
