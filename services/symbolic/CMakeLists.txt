# asymov::symbolic — PDDL parser, normaliser/grounder, relaxed heuristics, search, plan validator.
add_library(asymov_symbolic
  src/sexpr.cpp
  src/pddl_parser.cpp
  src/grounder.cpp
  src/ground_task.cpp
  src/numeric.cpp
  src/numeric_relaxation.cpp
  src/heuristic.cpp
  src/state_registry.cpp
  src/search.cpp
  src/search_ehc.cpp
  src/search_best_first.cpp
  src/landmarks.cpp
  src/search_lama.cpp
  src/validator.cpp
  src/on_effects.cpp
  src/plan_file.cpp
)
add_library(asymov::symbolic ALIAS asymov_symbolic)
target_include_directories(asymov_symbolic
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_symbolic PUBLIC asymov::core PRIVATE asymov::warnings)
asymov_install_library(asymov_symbolic symbolic ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(ASYMOV_BUILD_TESTS)
  add_executable(symbolic_test
    test/parser_errors_test.cpp
    test/grounding_test.cpp
    test/heuristic_test.cpp
    test/search_test.cpp
    test/landmarks_test.cpp
    test/validator_test.cpp
    test/ipc_test.cpp
    test/numeric_test.cpp
    test/input_limits_test.cpp
  )
  target_include_directories(symbolic_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(symbolic_test PRIVATE
    ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
  target_link_libraries(symbolic_test PRIVATE asymov::symbolic asymov::warnings GTest::gtest_main Threads::Threads)
  gtest_discover_tests(symbolic_test DISCOVERY_TIMEOUT 30)
endif()
