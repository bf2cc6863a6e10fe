<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- asymov_msgs: the asymov planner's request / result / progress messages for ROS 2 nodes.
     Copy (or symlink) this folder into a colcon workspace's src/ and `colcon build`. -->
<package format="3">
  <name>asymov_msgs</name>
  <version>0.1.0</version>
  <description>Plan request, result and progress messages, the Plan action and the ValidatePlan service of the asymov task-and-motion planner.</description>
  <maintainer email="asymov@example.org">asymov</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>nav_msgs</depend>
  <depend>action_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
