# The installed tree and the Debian package, as a user gets them: cmake --install into a temporary
# prefix + a consumer project built with find_package(asymov CONFIG) that plans B5; deploy/package.sh's
# .deb listed, extracted and run. Both need every binary built (they install the whole build).
add_test(NAME install.ConsumerProjectPlansB5WithTheInstalledPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME install.DebianPackageListsAndRuns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(install.ConsumerProjectPlansB5WithTheInstalledPackage install.DebianPackageListsAndRuns
                     PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "install")
