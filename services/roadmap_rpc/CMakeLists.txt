# asymov::roadmap_rpc — the roadmap service over DDS, caller's side: wire helpers shared with
# asymov-roadmap-worker (roadmap_codec), RoadmapClient (one worker), WorkerPool (the workers found
# through presence: balanced, parallel, bounded re-sends) and DistributedRoadmapBackend (the
# WorldModel's roadmaps grown by the workers). The worker itself lives in roadmap_worker/.
add_library(asymov_roadmap_rpc
  src/roadmap_codec.cpp
  src/roadmap_client.cpp
  src/worker_pool.cpp
  src/distributed_backend.cpp
)
add_library(asymov::roadmap_rpc ALIAS asymov_roadmap_rpc)
target_include_directories(asymov_roadmap_rpc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
asymov_install_library(asymov_roadmap_rpc roadmap_rpc ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_roadmap_rpc
  PUBLIC asymov::roadmap asymov::geometry asymov::plan asymov::transport asymov::idl asymov::core
         nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog asymov::warnings)

if(ASYMOV_BUILD_TESTS)
  add_executable(roadmap_rpc_test test/roadmap_codec_test.cpp)
  target_link_libraries(roadmap_rpc_test PRIVATE asymov::roadmap_rpc asymov::warnings GTest::gtest_main)
  target_compile_definitions(roadmap_rpc_test PRIVATE ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
  gtest_discover_tests(roadmap_rpc_test)
endif()
