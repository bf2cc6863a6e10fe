# Cross-library and multi-process tests (library unit tests live beside each library).
foreach(dir repo transport hybrid bench distributed security viewer ros2_interop ros2_action netns deploy install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
