# roadmap_worker/ — the asymov-roadmap CLI (build/extend/query a roadmap for a scene and robot, print
# statistics, render SVG). The DDS roadmap worker process will live here too (not yet).
if(NOT TARGET asymov::roadmap)
  message(WARNING "asymov-roadmap skipped: asymov::roadmap is not defined")
  return()
endif()

add_library(asymov_roadmap_cli STATIC src/roadmap_cli.cpp)
target_include_directories(asymov_roadmap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_roadmap_cli PUBLIC asymov::roadmap CLI11::CLI11 PRIVATE asymov::warnings)

add_executable(asymov-roadmap src/roadmap_cli_main.cpp)
target_link_libraries(asymov-roadmap PRIVATE asymov_roadmap_cli asymov::warnings)

if(ASYMOV_BUILD_TESTS)
  add_executable(roadmap_cli_test test/roadmap_cli_test.cpp)
  target_link_libraries(roadmap_cli_test PRIVATE asymov_roadmap_cli asymov::warnings GTest::gtest_main)
  target_compile_definitions(roadmap_cli_test PRIVATE
    ASYMOV_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../problems"
    ASYMOV_ROADMAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../services/roadmap/test/data"
    ASYMOV_ROADMAP_CLI="$<TARGET_FILE:asymov-roadmap>")
  add_dependencies(roadmap_cli_test asymov-roadmap)  # RealBinaryRuns starts the binary
  gtest_discover_tests(roadmap_cli_test DISCOVERY_TIMEOUT 30)
endif()
