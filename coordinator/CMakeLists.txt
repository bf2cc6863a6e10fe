# The coordinator process folder: `asymov` (plan with the embedded services or --distributed through
# a coordinator, validate, init, and the benchmark suite: bench, bench-gen, bench-octomap) and
# `asymov-coordinator` (the plan service over DDS, roadmaps grown by the roadmap workers).
add_library(asymov_bench STATIC bench_command.cpp bench_gen.cpp bench_families.cpp family_scene.cpp
  family_crate_wall.cpp family_relay.cpp family_clutter.cpp)
add_library(asymov::bench ALIAS asymov_bench)
target_include_directories(asymov_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asymov_bench
  PUBLIC asymov::core CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE asymov::hybrid asymov::plan asymov::geometry octomap octomath asymov::warnings)

# The plan service (CoordinatorService) as a private library: asymov-coordinator and the client side
# of `asymov plan --distributed` share its names and types.
add_library(asymov_coordinator_service STATIC coordinator_service.cpp remote_heuristic.cpp)
target_include_directories(asymov_coordinator_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asymov_coordinator_service
  PUBLIC asymov::roadmap_rpc asymov::symbolic_rpc asymov::hybrid asymov::plan asymov::transport asymov::idl
         asymov::core
  PRIVATE spdlog::spdlog asymov::warnings)

add_executable(asymov main.cpp planner_app.cpp distributed_plan.cpp)
target_link_libraries(asymov PRIVATE asymov::bench asymov_coordinator_service asymov::hybrid asymov::plan
                      asymov::transport CLI11::CLI11 nlohmann_json::nlohmann_json asymov::warnings)

# --ros2: the ROS 2 bridge in front of the plan service.
add_library(asymov_coordinator_ros2 STATIC ros2_frontend.cpp)
target_link_libraries(asymov_coordinator_ros2
  PUBLIC asymov_coordinator_service asymov::ros2
  PRIVATE asymov::geometry spdlog::spdlog asymov::warnings)

add_executable(asymov-coordinator coordinator_main.cpp)
target_link_libraries(asymov-coordinator PRIVATE asymov_coordinator_ros2 CLI11::CLI11 asymov::warnings)
