# asymov::symbolic_rpc — the task service's wire helpers (idl/task.idl) and TaskServiceClient, the
# caller's side of asymov-task-worker. The worker itself lives in task_worker/.
add_library(asymov_symbolic_rpc
  src/task_codec.cpp
  src/task_client.cpp
)
add_library(asymov::symbolic_rpc ALIAS asymov_symbolic_rpc)
target_include_directories(asymov_symbolic_rpc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
asymov_install_library(asymov_symbolic_rpc symbolic_rpc ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_symbolic_rpc
  PUBLIC asymov::symbolic asymov::transport asymov::idl asymov::core
  PRIVATE asymov::warnings)

if(ASYMOV_BUILD_TESTS)
  add_executable(symbolic_rpc_test test/task_codec_test.cpp)
  target_link_libraries(symbolic_rpc_test PRIVATE asymov::symbolic_rpc asymov::warnings GTest::gtest_main)
  gtest_discover_tests(symbolic_rpc_test)
endif()
