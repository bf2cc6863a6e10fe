# CPack: one Debian package with everything `cmake --install` installs (deploy/package.sh runs it):
# build/asymov_<version>_amd64.deb, installed under /usr, with the Debian runtime libraries it links
# found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME asymov)
set(CPACK_PACKAGE_VENDOR "asymov developers")
set(CPACK_PACKAGE_CONTACT "asymov developers <asymov@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Task-and-motion planner for teams of robots (aSyMov), as distributed services over Fast DDS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # asymov_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# postinst: the systemd units' service user (lib/sysusers.d/asymov.conf).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
