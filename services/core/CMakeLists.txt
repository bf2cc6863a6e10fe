# asymov::core — Status/StatusOr, deadlines and cancellation, diagnostics, exit codes.
add_library(asymov_core
  src/status.cpp
  src/diagnostics.cpp
)
add_library(asymov::core ALIAS asymov_core)
target_include_directories(asymov_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_core PRIVATE asymov::warnings)

if(ASYMOV_BUILD_TESTS)
  add_executable(core_test test/status_test.cpp)
  target_link_libraries(core_test PRIVATE asymov::core asymov::warnings GTest::gtest_main)
  gtest_discover_tests(core_test)
endif()
