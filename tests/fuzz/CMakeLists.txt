# libFuzzer harnesses (issue 17), built only by a configuration of their own:
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DASYMOV_BUILD_FUZZERS=ON   (deploy/fuzz.sh does it)
# Everything in that build carries -fsanitize=fuzzer-no-link,address,undefined; the harnesses link
# libFuzzer's main. Seeds come from problems/ (deploy/fuzz.sh).
foreach(_fuzzer pddl scene plan wire)
  add_executable(fuzz_${_fuzzer} ${_fuzzer}_fuzzer.cpp)
  target_link_options(fuzz_${_fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_pddl PRIVATE asymov::symbolic asymov::warnings)
target_link_libraries(fuzz_scene PRIVATE asymov::geometry asymov::warnings)
target_link_libraries(fuzz_plan PRIVATE asymov::plan asymov::warnings)
target_link_libraries(fuzz_wire PRIVATE asymov_roadmap_worker_app asymov_task_worker_app asymov::ros2_idl
                      asymov::warnings)
target_compile_definitions(fuzz_wire PRIVATE ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
