# asymov::core — Status/StatusOr, deadlines and cancellation, diagnostics, exit codes, the project
# version and install-relative data folders.
configure_file(include/asymov/core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/asymov/core/version.h @ONLY)
add_library(asymov_core
  src/status.cpp
  src/diagnostics.cpp
  src/data_paths.cpp
  src/process_memory.cpp
)
add_library(asymov::core ALIAS asymov_core)
target_include_directories(asymov_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(asymov_core PRIVATE asymov::warnings)
asymov_install_library(asymov_core core ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)

if(ASYMOV_BUILD_TESTS)
  add_executable(core_test test/status_test.cpp test/data_paths_test.cpp test/worker_threads_test.cpp)
  target_link_libraries(core_test PRIVATE asymov::core asymov::warnings GTest::gtest_main)
  gtest_discover_tests(core_test)
endif()
