# Tests of the benchmark suite: B6 generator reproducibility, generated instances load and plan,
# the generated families (reproducible, in bounds, one small instance each planned and validated),
# the OctoMap maker, table figures, and `asymov bench` on B5 over 2 seeds (real subprocesses).
add_executable(bench_test bench_gen_test.cpp bench_command_test.cpp family_gen_test.cpp)
target_link_libraries(bench_test PRIVATE asymov::bench asymov::geometry asymov::symbolic asymov::warnings GTest::gtest_main octomap octomath)
target_compile_definitions(bench_test PRIVATE ASYMOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              ASYMOV_BIN="$<TARGET_FILE:asymov>")
add_dependencies(bench_test asymov)
gtest_discover_tests(bench_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
