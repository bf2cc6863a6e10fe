# Distributed planning with real processes (asymov-coordinator, asymov-roadmap-worker, asymov plan
# --distributed) and the distributed benchmark script (run_benchmarks.sh, not a ctest).
find_program(FAST_DISCOVERY_SERVER fast-discovery-server REQUIRED)  # Debian fastdds-tools
add_executable(distributed_test distributed_test.cpp team_recovery_test.cpp)
target_include_directories(distributed_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
target_link_libraries(distributed_test PRIVATE asymov::roadmap_rpc asymov::transport nlohmann_json::nlohmann_json
                      asymov::warnings GTest::gtest_main)
target_compile_definitions(distributed_test PRIVATE
  ROADMAP_WORKER_BIN="$<TARGET_FILE:asymov-roadmap-worker>"
  COORDINATOR_BIN="$<TARGET_FILE:asymov-coordinator>"
  TASK_WORKER_BIN="$<TARGET_FILE:asymov-task-worker>"
  ASYMOV_BIN="$<TARGET_FILE:asymov>"
  FAST_DISCOVERY_SERVER="${FAST_DISCOVERY_SERVER}"
  # Built by tests/ros2_interop when Cyclone DDS is there; the ROS 2 test skips itself otherwise.
  CYCLONE_ROS2_NODE="${CMAKE_BINARY_DIR}/bin/cyclone_ros2_node"
  ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
add_dependencies(distributed_test asymov-roadmap-worker asymov-task-worker asymov-coordinator asymov)
# RUN_SERIAL: these start 3-5 DDS processes each and SIGKILL/SIGSTOP some; run next to each other
# they were seen to hang at start-up (children printing nothing within 30 s) on the 2-core machine.
gtest_discover_tests(distributed_test PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE LABELS "distributed;multiprocess")

# The coordinator service's input checks, without DDS.
add_executable(coordinator_service_test coordinator_service_test.cpp)
target_link_libraries(coordinator_service_test PRIVATE asymov_coordinator_ros2 asymov::warnings GTest::gtest_main)
gtest_discover_tests(coordinator_service_test)

# Roadmap growth with 1 vs N workers (a benchmark: prints figures, not a ctest).
if(ASYMOV_BUILD_BENCHMARKS)
  add_executable(distributed_growth_bench growth_bench.cpp)
  target_include_directories(distributed_growth_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
  target_link_libraries(distributed_growth_bench PRIVATE asymov::roadmap_rpc asymov::transport CLI11::CLI11
                        asymov::warnings)
  target_compile_definitions(distributed_growth_bench PRIVATE
    ROADMAP_WORKER_BIN="$<TARGET_FILE:asymov-roadmap-worker>" ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
  add_dependencies(distributed_growth_bench asymov-roadmap-worker)
endif()
