# asymov::roadmap — multi-roadmaps of aSyMov §2.1: transit (TI) and transfer (TA) roadmaps per body,
# visibility PRM with useful cycles over OMPL state spaces, lazy validation against other bodies,
# shortest path to any target, shortcutting, time parameterisation, persistence, SVG rendering.
if(NOT TARGET asymov::geometry)
  message(WARNING "asymov::roadmap skipped: asymov::geometry is not defined yet")
  return()
endif()

add_library(asymov_roadmap
  src/steering_space.cpp
  src/check_cache.cpp
  src/incremental_dijkstra.cpp
  src/roadmap.cpp
  src/roadmap_query.cpp
  src/blocker_query.cpp
  src/constraint_removal.cpp
  src/roadmap_persistence.cpp
  src/path_processing.cpp
  src/roadmap_backend.cpp
  src/svg.cpp
)
add_library(asymov::roadmap ALIAS asymov_roadmap)
target_include_directories(asymov_roadmap PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
asymov_install_library(asymov_roadmap roadmap ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_roadmap
  PUBLIC asymov::core asymov::geometry asymov::ompl
  PRIVATE asymov::warnings)

if(ASYMOV_BUILD_TESTS)
  add_executable(roadmap_test
    test/test_scenes.cpp
    test/steering_space_test.cpp
    test/roadmap_test.cpp
    test/query_test.cpp
    test/blocker_query_test.cpp
    test/persistence_test.cpp
    test/path_processing_test.cpp
    test/b1_roadmap_test.cpp
    test/static_edge_test.cpp
  )
  target_link_libraries(roadmap_test PRIVATE asymov::roadmap asymov::warnings GTest::gtest_main)
  target_compile_definitions(roadmap_test PRIVATE
    ASYMOV_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../problems"
    ASYMOV_ROADMAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  gtest_discover_tests(roadmap_test DISCOVERY_TIMEOUT 30)
endif()

if(ASYMOV_BUILD_BENCHMARKS)
  add_executable(roadmap_benchmark benchmark/roadmap_benchmark.cpp)
  target_link_libraries(roadmap_benchmark PRIVATE asymov::roadmap asymov::warnings benchmark::benchmark)
  target_compile_definitions(roadmap_benchmark PRIVATE ASYMOV_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../problems")
endif()
