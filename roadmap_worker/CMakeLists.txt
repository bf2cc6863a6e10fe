# roadmap_worker/ — the asymov-roadmap CLI (build/extend/query a roadmap for a scene and robot, print
# statistics, render SVG) and asymov-roadmap-worker (the roadmaps served over DDS, idl/roadmap.idl).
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

# asymov-roadmap-worker: owns the roadmaps of a scene and serves them over DDS (role "roadmap").
if(TARGET asymov::transport AND TARGET asymov::idl)
  # The app class (handlers, registration) as a private library: the worker and its test use it.
  add_library(asymov_roadmap_worker_app STATIC src/roadmap_worker_app.cpp)
  target_include_directories(asymov_roadmap_worker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(asymov_roadmap_worker_app PUBLIC asymov::roadmap_rpc asymov::roadmap asymov::geometry asymov::transport
                        asymov::idl asymov::core PRIVATE asymov::warnings)
  add_executable(asymov-roadmap-worker src/worker_main.cpp)
  target_link_libraries(asymov-roadmap-worker PRIVATE asymov_roadmap_worker_app asymov::ros2_graph CLI11::CLI11 asymov::warnings)

  if(ASYMOV_BUILD_TESTS)
    # Multi-process: starts the real asymov-roadmap-worker and compares it with the library.
    add_executable(roadmap_worker_dds_test test/roadmap_worker_dds_test.cpp)
    target_include_directories(roadmap_worker_dds_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
    target_link_libraries(roadmap_worker_dds_test PRIVATE asymov_roadmap_worker_app asymov::warnings
                          GTest::gtest_main)
    target_compile_definitions(roadmap_worker_dds_test PRIVATE
      ROADMAP_WORKER_BIN="$<TARGET_FILE:asymov-roadmap-worker>" ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
    add_dependencies(roadmap_worker_dds_test asymov-roadmap-worker)
    gtest_discover_tests(roadmap_worker_dds_test PROPERTIES TIMEOUT 120 LABELS "roadmap_worker;multiprocess")

    # The "grow" handler (distributed roadmaps, persistence, reuse) called directly, without DDS.
    add_executable(roadmap_worker_grow_test test/roadmap_worker_grow_test.cpp)
    target_link_libraries(roadmap_worker_grow_test PRIVATE asymov_roadmap_worker_app asymov::warnings GTest::gtest_main)
    target_compile_definitions(roadmap_worker_grow_test PRIVATE ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
    gtest_discover_tests(roadmap_worker_grow_test)
  endif()
else()
  message(WARNING "asymov-roadmap-worker skipped: asymov::transport or asymov::idl is not defined")
endif()
