# asymov::idl — C++ types and PubSubTypes generated from the .idl files below by fastddsgen at build
# time (into the build tree; generated code is never committed). To add a service's IDL file, add its
# name to ASYMOV_IDL_FILES: that is the only change needed.
set(ASYMOV_IDL_FILES
  common.idl
  presence.idl
  envelope.idl
  task.idl
  roadmap.idl
  plan_service.idl
)

set(idl_out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/asymov/idl)
set(idl_tmp_dir ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
set(idl_inputs)
set(idl_outputs)
set(idl_sources)
foreach(idl ${ASYMOV_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  list(APPEND idl_inputs ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
  set(outs ${idl_out_dir}/${stem}.h ${idl_out_dir}/${stem}.cxx
           ${idl_out_dir}/${stem}PubSubTypes.h ${idl_out_dir}/${stem}PubSubTypes.cxx)
  list(APPEND idl_outputs ${outs})
  list(APPEND idl_sources ${idl_out_dir}/${stem}.cxx ${idl_out_dir}/${stem}PubSubTypes.cxx)
endforeach()

# One fastddsgen run for all files (one JVM start). Any IDL change regenerates everything, since
# files include each other. The output and temp directories must exist before fastddsgen runs.
add_custom_command(
  OUTPUT ${idl_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${idl_out_dir} ${idl_tmp_dir}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${idl_out_dir} -t ${idl_tmp_dir}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_inputs}
  DEPENDS ${idl_inputs}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen: generating C++ types for ${ASYMOV_IDL_FILES}"
  VERBATIM)

add_library(asymov_idl ${idl_sources})
add_library(asymov::idl ALIAS asymov_idl)
# Consumers include <asymov/idl/envelope.h>; generated headers include each other by bare name.
target_include_directories(asymov_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                                                    $<BUILD_INTERFACE:${idl_out_dir}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/asymov/idl>)
asymov_install_library(asymov_idl idl ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(asymov_idl PUBLIC fastrtps fastcdr PRIVATE asymov::warnings)
# Generated code is not ours to fix: keep the project's warnings but do not fail on unused
# parameters in it.
target_compile_options(asymov_idl PRIVATE -Wno-unused-parameter)

# ROS 2 wire types (nav_msgs, visualization_msgs, asymov_msgs ...): asymov::ros2_idl.
add_subdirectory(ros2)
