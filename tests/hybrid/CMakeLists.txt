# End-to-end tests of the hybrid planner: B1 (holonomic and car-like) and B5 solved and independently
# validated, back-propagation ablation, bad-input errors, shared roadmaps, and the `asymov` CLI.
add_executable(hybrid_test hybrid_search_test.cpp domain_binding_test.cpp world_model_test.cpp frontier_test.cpp)
target_link_libraries(hybrid_test PRIVATE asymov::hybrid asymov::plan asymov::warnings GTest::gtest_main)
target_include_directories(hybrid_test PRIVATE ${PROJECT_SOURCE_DIR}/services/hybrid/src)  # frontier.h
target_compile_definitions(hybrid_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               ASYMOV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(hybrid_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# hostile_input_cli_test.cpp: issue 17's hostile inputs given to `asymov` and `asymov-task`.
add_executable(asymov_cli_test asymov_cli_test.cpp hostile_input_cli_test.cpp)
target_link_libraries(asymov_cli_test PRIVATE asymov::plan asymov::core asymov::warnings GTest::gtest_main)
target_compile_definitions(asymov_cli_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                   ASYMOV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                   ASYMOV_BIN="$<TARGET_FILE:asymov>"
                                                   ASYMOV_TASK_BIN="$<TARGET_FILE:asymov-task>")
add_dependencies(asymov_cli_test asymov asymov-task)
gtest_discover_tests(asymov_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The benchmark suite for one fixed seed each (B4, B7, a generated B6 (2, 4, 2)); B6 needs the
# generator of asymov::bench.
add_executable(benchmark_problems_test benchmark_problems_test.cpp)
target_link_libraries(benchmark_problems_test PRIVATE asymov::hybrid asymov::plan asymov::bench asymov::warnings
                                                      GTest::gtest_main)
target_compile_definitions(benchmark_problems_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(benchmark_problems_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Plan quality of the benchmark suite through the whole pipeline (one fixed seed each): no motion
# that goes nowhere, no object put back where it was taken from, every robot free at the end.
add_executable(plan_quality_test plan_quality_test.cpp)
target_link_libraries(plan_quality_test PRIVATE asymov::hybrid asymov::plan asymov::bench asymov::warnings
                                                GTest::gtest_main)
target_compile_definitions(plan_quality_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(plan_quality_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Goals walled off from their object (B1 with its door walled up, tests/hybrid/data) said before
# the search; every benchmark problem passes the check.
add_executable(goal_reachability_test goal_reachability_test.cpp)
target_link_libraries(goal_reachability_test PRIVATE asymov::hybrid asymov::plan asymov::warnings GTest::gtest_main)
target_compile_definitions(goal_reachability_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                          ASYMOV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(goal_reachability_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Issue 17 §5: real plans of B1, B1 car-like, B2, B5 and a concurrent B6 (4, 8, 4) pass the validator, and
# each of their semantic mutations (too fast, wrong kind, causal order, symbolic action away from its
# region or while driving, the world changed against the scene...) is rejected with its reason.
add_executable(plan_mutation_test plan_mutation_test.cpp)
target_link_libraries(plan_mutation_test PRIVATE asymov::hybrid asymov::plan asymov::bench asymov::warnings
                                                 GTest::gtest_main)
target_compile_definitions(plan_mutation_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(plan_mutation_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
