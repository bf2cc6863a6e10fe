# asymov::ros2_idl — C++ types for the ROS 2 messages asymov speaks (builtin_interfaces, std_msgs,
# geometry_msgs, nav_msgs, sensor_msgs, visualization_msgs, unique_identifier_msgs, action_msgs, asymov_msgs,
# rmw_dds_common), generated at build time by
# fastddsgen -typeros2 from the .idl files below (DDS type names pkg::msg::dds_::Name_, wire layout of
# the ROS 2 interface definitions). Headers: <PKG/msg/Name.h>, <PKG/msg/NamePubSubTypes.h>.
# The same .idl files feed Cyclone DDS's idlc in tests/ros2_interop (ASYMOV_ROS2_IDL_DIR).
set(ASYMOV_ROS2_MSGS
  builtin_interfaces/msg/Time
  builtin_interfaces/msg/Duration
  std_msgs/msg/Header
  std_msgs/msg/ColorRGBA
  geometry_msgs/msg/Point
  geometry_msgs/msg/Vector3
  geometry_msgs/msg/Quaternion
  geometry_msgs/msg/Pose
  geometry_msgs/msg/PoseStamped
  nav_msgs/msg/Path
  sensor_msgs/msg/CompressedImage
  visualization_msgs/msg/UVCoordinate
  visualization_msgs/msg/MeshFile
  visualization_msgs/msg/Marker
  visualization_msgs/msg/MarkerArray
  asymov_msgs/msg/PlanRequest
  asymov_msgs/msg/PlanResult
  asymov_msgs/msg/PlanProgress
  asymov_msgs/srv/ValidatePlan_Request
  asymov_msgs/srv/ValidatePlan_Response
  unique_identifier_msgs/msg/UUID
  action_msgs/msg/GoalInfo
  action_msgs/msg/GoalStatus
  action_msgs/msg/GoalStatusArray
  action_msgs/srv/CancelGoal_Request
  action_msgs/srv/CancelGoal_Response
  asymov_msgs/action/Plan_Goal
  asymov_msgs/action/Plan_Result
  asymov_msgs/action/Plan_Feedback
  asymov_msgs/action/Plan_SendGoal_Request
  asymov_msgs/action/Plan_SendGoal_Response
  asymov_msgs/action/Plan_GetResult_Request
  asymov_msgs/action/Plan_GetResult_Response
  asymov_msgs/action/Plan_FeedbackMessage
  rmw_dds_common/msg/Gid
  rmw_dds_common/msg/NodeEntitiesInfo
  rmw_dds_common/msg/ParticipantEntitiesInfo
)
set(ASYMOV_ROS2_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "root of the ROS 2 .idl files")
set(ASYMOV_ROS2_IDL_MSGS ${ASYMOV_ROS2_MSGS} CACHE INTERNAL "pkg/msg/Name of every ROS 2 .idl file")

set(ros2_out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ros2_flat_dir ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_flat)
set(ros2_tmp_dir ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
set(ros2_inputs)
set(ros2_outputs)
set(ros2_sources)
set(ros2_stems)
foreach(msg ${ASYMOV_ROS2_MSGS})
  get_filename_component(stem ${msg} NAME)
  if(stem IN_LIST ros2_stems)
    # fastddsgen writes every file flat into one directory (copied into pkg/msg/ afterwards).
    message(FATAL_ERROR "idl/ros2: two messages named ${stem}: file names must be unique")
  endif()
  list(APPEND ros2_stems ${stem})
  list(APPEND ros2_inputs ${CMAKE_CURRENT_SOURCE_DIR}/${msg}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND ros2_outputs ${ros2_out_dir}/${msg}${suffix})
  endforeach()
  list(APPEND ros2_sources ${ros2_out_dir}/${msg}.cxx ${ros2_out_dir}/${msg}PubSubTypes.cxx)
endforeach()

string(REPLACE ";" "|" ros2_msgs_arg "${ASYMOV_ROS2_MSGS}")  # a list cannot cross COMMAND args

# One fastddsgen run (one JVM start) into a flat scratch directory, then each file is copied to
# generated/<pkg>/msg/, where the generated #include "<pkg>/msg/<Name>.h" lines expect it.
add_custom_command(
  OUTPUT ${ros2_outputs}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ros2_flat_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ros2_flat_dir} ${ros2_tmp_dir}
  COMMAND ${FASTDDSGEN} -replace -cs -typeros2 -d ${ros2_flat_dir} -t ${ros2_tmp_dir}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${ros2_inputs}
  COMMAND ${CMAKE_COMMAND} -DFLAT_DIR=${ros2_flat_dir} -DOUT_DIR=${ros2_out_dir}
          -DMSGS=${ros2_msgs_arg} -P ${CMAKE_CURRENT_SOURCE_DIR}/place_generated.cmake
  DEPENDS ${ros2_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/place_generated.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen -typeros2: generating the ROS 2 message types"
  VERBATIM)

add_library(asymov_ros2_idl ${ros2_sources})
add_library(asymov::ros2_idl ALIAS asymov_ros2_idl)
target_include_directories(asymov_ros2_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${ros2_out_dir}>)
# Its headers are private to asymov::ros2 (they would clash with a ROS 2 install): only the library is installed.
set_target_properties(asymov_ros2_idl PROPERTIES EXPORT_NAME ros2_idl)
install(TARGETS asymov_ros2_idl EXPORT asymov-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
target_link_libraries(asymov_ros2_idl PUBLIC fastrtps fastcdr PRIVATE asymov::warnings)
# Generated code is not ours to fix (same exception as asymov::idl).
target_compile_options(asymov_ros2_idl PRIVATE -Wno-unused-parameter)
