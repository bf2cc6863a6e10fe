# The coordinator process folder: `asymov` (plan with the embedded services, validate, init, and the
# benchmark suite: bench, bench-gen, bench-octomap).
add_library(asymov_bench STATIC bench_command.cpp bench_gen.cpp)
add_library(asymov::bench ALIAS asymov_bench)
target_include_directories(asymov_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asymov_bench
  PUBLIC asymov::core CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE asymov::hybrid asymov::plan asymov::geometry octomap octomath asymov::warnings)

add_executable(asymov main.cpp planner_app.cpp)
target_link_libraries(asymov PRIVATE asymov::bench asymov::hybrid asymov::plan CLI11::CLI11 nlohmann_json::nlohmann_json asymov::warnings)
