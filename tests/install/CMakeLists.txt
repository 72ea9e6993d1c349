# The installed package as another project uses it (tests/install/install_test.sh): installs into
# a scratch prefix and builds tests/install/consumer with find_package and with pkg-config.
add_test(NAME install_and_consume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600 LABELS install)

# The Debian package (CPack) checked by dpkg-deb and unpacked by dpkg -x (tests/install/deb_test.sh).
add_test(NAME debian_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(debian_package PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS install)
