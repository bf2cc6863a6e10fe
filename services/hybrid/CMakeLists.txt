# asymov::hybrid — the aSyMov hybrid search (paper §2.3–§4): domain binding, action meaning,
# geometric states, action validation with accessibility lists, back-propagation, learning actions,
# and extraction of the plan.
add_library(asymov_hybrid
  src/domain_binding.cpp
  src/action_meaning.cpp
  src/world_model.cpp
  src/action_validator.cpp
  src/hybrid_search.cpp
  src/robot_portfolio.cpp
  src/plan_builder.cpp
  src/plan_shortening.cpp
  src/plan_relinking.cpp
  src/goal_reachability.cpp
  src/basic_problem.cpp
  src/team_schedule.cpp
  src/timed_track.cpp
  src/planning_pipeline.cpp
  src/heuristic_service.cpp
)
add_library(asymov::hybrid ALIAS asymov_hybrid)
target_include_directories(asymov_hybrid PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
asymov_install_library(asymov_hybrid hybrid ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_hybrid
  PUBLIC asymov::core asymov::symbolic asymov::geometry asymov::roadmap asymov::plan
  PRIVATE asymov::warnings)
