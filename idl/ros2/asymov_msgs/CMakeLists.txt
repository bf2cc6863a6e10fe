# asymov_msgs — ament package for a ROS 2 workspace (colcon build). NOT part of the asymov CMake
# tree: asymov builds the same types from the .idl files beside the .msg files (idl/ros2/CMakeLists.txt).
cmake_minimum_required(VERSION 3.8)
project(asymov_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/PlanRequest.msg"
  "msg/PlanResult.msg"
  "msg/PlanProgress.msg"
  "srv/ValidatePlan.srv"
  "action/Plan.action"
  DEPENDENCIES nav_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
