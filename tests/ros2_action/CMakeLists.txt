# The ROS 2 action asymov_msgs/action/Plan of asymov-coordinator --ros2, driven by a client written to
# rmw_fastrtps_cpp's conventions (plain Fast DDS, the types of idl/ros2), against real processes.
if(NOT ASYMOV_BUILD_TESTS OR NOT TARGET asymov-coordinator OR NOT TARGET asymov-roadmap-worker
   OR NOT TARGET asymov-task-worker)
  return()
endif()
add_executable(plan_action_test plan_action_test.cpp)
target_include_directories(plan_action_test PRIVATE
  ${CMAKE_SOURCE_DIR}/tests/transport             # child_process.h
  ${CMAKE_SOURCE_DIR}/services/ros2_bridge/test)  # private_domain.h
target_link_libraries(plan_action_test PRIVATE asymov::ros2_idl asymov::plan nlohmann_json::nlohmann_json
                                               fastrtps asymov::warnings GTest::gtest_main)
target_compile_definitions(plan_action_test PRIVATE
  ASYMOV_COORDINATOR="$<TARGET_FILE:asymov-coordinator>"
  ASYMOV_ROADMAP_WORKER="$<TARGET_FILE:asymov-roadmap-worker>"
  ASYMOV_TASK_WORKER="$<TARGET_FILE:asymov-task-worker>"
  ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(plan_action_test asymov-coordinator asymov-roadmap-worker asymov-task-worker)
gtest_discover_tests(plan_action_test PROPERTIES TIMEOUT 300 LABELS "ros2;multiprocess")
