# The coordinator process folder: `asymov` (plan with the embedded services, validate).
add_executable(asymov main.cpp planner_app.cpp)
target_link_libraries(asymov PRIVATE asymov::hybrid asymov::plan CLI11::CLI11 nlohmann_json::nlohmann_json asymov::warnings)
