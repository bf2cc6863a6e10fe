# asymov::ros2 — the ROS 2 bridge: scene, plan, progress and results published with ROS 2 topic and
# type names and QoS over plain Fast DDS, plan requests accepted from ROS 2 nodes (docs/ros2.md).
# asymov::ros2_graph — topic names, ROS 2 QoS and the node on ros_discovery_info (GraphNode): what
# a worker needs to be a ROS 2 node, without the bridge.
add_library(asymov_ros2_graph
  src/topics.cpp
  src/ros2_qos.cpp
  src/graph_node.cpp
)
add_library(asymov::ros2_graph ALIAS asymov_ros2_graph)
target_include_directories(asymov_ros2_graph PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_ros2_graph PUBLIC asymov::core asymov::transport
                                        PRIVATE asymov::ros2_idl CLI11::CLI11 asymov::warnings)
asymov_install_library(asymov_ros2_graph ros2_graph)  # headers: with asymov_ros2

add_library(asymov_ros2
  src/messages.cpp
  src/dds_conversions.cpp
  src/markers.cpp
  src/ros2_bridge.cpp
  src/validate_plan_service.cpp
  src/plan_action_server.cpp
)
add_library(asymov::ros2 ALIAS asymov_ros2)
target_include_directories(asymov_ros2 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_ros2
  PUBLIC asymov::core asymov::geometry asymov::plan asymov::transport asymov::ros2_graph
  PRIVATE asymov::ros2_idl spdlog::spdlog asymov::warnings)
asymov_install_library(asymov_ros2 ros2 ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(ASYMOV_BUILD_TESTS)
  add_executable(ros2_bridge_test test/robot_paths_test.cpp test/markers_test.cpp test/wire_layout_test.cpp
                                 test/ros2_bridge_test.cpp ${PROJECT_SOURCE_DIR}/services/plan/test/plan_fixture.cpp)
  # The tests read the DDS types and the internal conversions directly; plans from the plan tests' fixture.
  target_include_directories(ros2_bridge_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                      ${PROJECT_SOURCE_DIR}/services/plan/test)
  target_compile_definitions(ros2_bridge_test PRIVATE ASYMOV_PLAN_TEST_DATA="${PROJECT_SOURCE_DIR}/services/plan/test/data")
  target_link_libraries(ros2_bridge_test PRIVATE asymov::ros2 asymov::ros2_idl asymov::warnings GTest::gtest_main)
  gtest_discover_tests(ros2_bridge_test PROPERTIES TIMEOUT 60 LABELS "ros2")
endif()

# Conversion + serialisation cost of plans of growing size (not a ctest).
if(ASYMOV_BUILD_BENCHMARKS)
  add_executable(ros2_bridge_benchmark bench/ros2_bridge_benchmark.cpp)
  target_include_directories(ros2_bridge_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(ros2_bridge_benchmark PRIVATE asymov::ros2 asymov::ros2_idl benchmark::benchmark
                                                      asymov::warnings)
endif()
