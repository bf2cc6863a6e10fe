# asymov-task: command-line front end of the symbolic engine (plan / validate / bench).
# asymov-task-worker: the symbolic engine served over DDS (idl/task.idl; client in services/symbolic_rpc).
add_executable(asymov-task
  src/task_main.cpp
  src/plan_command.cpp
  src/bench_command.cpp
)
target_include_directories(asymov-task PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(asymov-task PRIVATE
  ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")  # bench default in a build tree
target_link_libraries(asymov-task PRIVATE asymov::symbolic asymov::core CLI11::CLI11 asymov::warnings)

# The app class (handlers, registration) as a private library: the worker and the wire fuzzer use it.
add_library(asymov_task_worker_app STATIC src/task_worker_app.cpp)
target_include_directories(asymov_task_worker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_task_worker_app PUBLIC asymov::symbolic_rpc asymov::symbolic asymov::transport
                      asymov::core PRIVATE asymov::warnings)
add_executable(asymov-task-worker src/worker_main.cpp)
target_link_libraries(asymov-task-worker PRIVATE asymov_task_worker_app asymov::ros2_graph CLI11::CLI11 asymov::warnings)

if(ASYMOV_BUILD_TESTS)
    # Multi-process: starts the real asymov-task-worker and talks to it with TaskServiceClient.
  add_executable(task_worker_dds_test test/task_worker_dds_test.cpp)
  target_include_directories(task_worker_dds_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
  target_link_libraries(task_worker_dds_test PRIVATE asymov::symbolic_rpc asymov::symbolic asymov::transport
                        asymov::warnings GTest::gtest_main)
  target_compile_definitions(task_worker_dds_test PRIVATE
    TASK_WORKER_BIN="$<TARGET_FILE:asymov-task-worker>"
    ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems"
    FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
  add_dependencies(task_worker_dds_test asymov-task-worker)
  gtest_discover_tests(task_worker_dds_test PROPERTIES TIMEOUT 120 LABELS "task_worker;multiprocess")

  # Bad flags are input errors (exit 30) that name the flag.
  add_test(NAME asymov_task_worker_bad_domain_flag
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task-worker> -DEXPECT=30
                   "-DARGS=--domain|999" "-DMATCH=--domain" -P ${CMAKE_CURRENT_SOURCE_DIR}/test/expect_exit.cmake)
  add_test(NAME asymov_task_worker_bad_threads_flag
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task-worker> -DEXPECT=30
                   "-DARGS=--threads|0" "-DMATCH=--threads" -P ${CMAKE_CURRENT_SOURCE_DIR}/test/expect_exit.cmake)

  # Evaluations/s over DDS vs in process (not a ctest: run build/bin/task_worker_dds_bench).
  add_executable(task_worker_dds_bench test/task_worker_dds_bench.cpp)
  target_include_directories(task_worker_dds_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
  target_link_libraries(task_worker_dds_bench PRIVATE asymov::symbolic_rpc asymov::symbolic asymov::transport
                        CLI11::CLI11 asymov::warnings)
  target_compile_definitions(task_worker_dds_bench PRIVATE
    TASK_WORKER_BIN="$<TARGET_FILE:asymov-task-worker>" ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
  add_dependencies(task_worker_dds_bench asymov-task-worker)

  set(_ipc ${PROJECT_SOURCE_DIR}/problems/ipc)
  set(_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/test)
  # CLI runs on small and medium IPC problems (the bench command covers all of them).
  foreach(_case
      "blocks:domain.pddl:probBLOCKS-8-0.pddl:ehc"
      "briefcaseworld:domain.pddl:pfile3.pddl:ehc"
      "miconic-simpleadl:domain.pddl:s10-0.pddl:ehc"
      "elevators-sat08-strips:p01-domain.pddl:p01.pddl:wastar"
      "gripper:domain.pddl:prob05.pddl:gbfs"
      "logistics00:domain.pddl:problogistics-8-0.pddl:ehc"
      "depot:domain.pddl:pfile3.pddl:ehc"
      "rovers:domain.pddl:p05.pddl:ehc"
      "satellite:domain.pddl:p05-pfile5.pddl:ehc")
    string(REPLACE ":" ";" _parts "${_case}")
    list(GET _parts 0 _dom)
    list(GET _parts 1 _dfile)
    list(GET _parts 2 _pfile)
    list(GET _parts 3 _search)
    add_test(NAME asymov_task_plan_${_dom}_${_pfile}
             COMMAND asymov-task plan ${_ipc}/${_dom}/${_dfile} ${_ipc}/${_dom}/${_pfile}
                     --search ${_search} --time-limit 60)
  endforeach()
  set(_expect ${_fixtures}/expect_exit.cmake)
  set(_gripper ${_ipc}/gripper/domain.pddl|${_ipc}/gripper/prob01.pddl)
  add_test(NAME asymov_task_validate_rejects_broken_plan
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=12
                   "-DARGS=validate|${_gripper}|${_fixtures}/gripper_prob01_broken.plan"
                   "-DMATCH=step 2 \\(pick ball3 rooma left\\): precondition not satisfied: \\(free left\\)"
                   -P ${_expect})
  add_test(NAME asymov_task_validate_accepts_plan
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=0
                   "-DARGS=validate|${_gripper}|${_fixtures}/gripper_prob01.plan"
                   "-DMATCH=plan valid: 11 steps, cost = 11" -P ${_expect})
  add_test(NAME asymov_task_input_error_exit_code
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=30
                   "-DARGS=plan|${_fixtures}/bad_domain.pddl|${_ipc}/gripper/prob01.pddl"
                   "-DMATCH=bad_domain.pddl:7:48: wrong arity for predicate 'at-robby'.*bad_domain.pddl:8:19: undefined predicate 'at-robbie'"
                   -P ${_expect})
  add_test(NAME asymov_task_plan_writes_valid_plan_file
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=0
                   "-DARGS=plan|${_ipc}/miconic-simpleadl/domain.pddl|${_ipc}/miconic-simpleadl/s5-0.pddl|-o|${CMAKE_CURRENT_BINARY_DIR}/s5-0.plan"
                   "-DMATCH=; cost = [0-9]+ \\(unit cost\\)" -P ${_expect})
  add_test(NAME asymov_task_validate_own_plan_file
           COMMAND asymov-task validate ${_ipc}/miconic-simpleadl/domain.pddl ${_ipc}/miconic-simpleadl/s5-0.pddl
                   ${CMAKE_CURRENT_BINARY_DIR}/s5-0.plan)
  set_tests_properties(asymov_task_validate_own_plan_file PROPERTIES DEPENDS asymov_task_plan_writes_valid_plan_file)
  add_test(NAME asymov_task_unsolvable_exit_code
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=10
                   "-DARGS=plan|${_ipc}/gripper/domain.pddl|${_fixtures}/gripper_unsolvable.pddl" -P ${_expect})
  # Numeric fluents: plan, validate, print the metric's value.
  set(_zeno ${CMAKE_SOURCE_DIR}/problems/ipc-numeric/zenotravel)
  add_test(NAME asymov_task_plan_numeric_prints_metric
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=0
                   "-DARGS=plan|${_zeno}/domain.pddl|${_zeno}/pfile5.pddl|--search|lama"
                   "-DMATCH=; metric minimize [(][+] [(][*] 1 [(]total-time[)][)] [(][*] 2 [(]total-fuel-used[)][)][)] = [0-9]+"
                   -P ${_expect})
  # deploy/ipc-gen.py's instances are valid PDDL that asymov-task solves (blocksworld, 12 blocks).
  find_program(PYTHON3 python3)
  if(PYTHON3)
    add_test(NAME asymov_task_plans_a_generated_ipc_instance
             COMMAND bash -c "'${PYTHON3}' '${CMAKE_SOURCE_DIR}/deploy/ipc-gen.py' --domain blocks --size 12 --seed 3 > '${CMAKE_CURRENT_BINARY_DIR}/gen-blocks-12.pddl' && '$<TARGET_FILE:asymov-task>' plan '${_ipc}/blocks/domain.pddl' '${CMAKE_CURRENT_BINARY_DIR}/gen-blocks-12.pddl' --search lama --time-limit 60")
  endif()
  add_test(NAME asymov_task_plan_improves_the_cost_while_time_remains
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=0
                   "-DARGS=plan|${_ipc}/gripper/domain.pddl|${_ipc}/gripper/prob05.pddl|--search|lama|--improve|120"
                   "-DMATCH=; cost = 35 [(]unit cost[)].*; improved: cost 45 -> [0-9 >-]*35 [(][0-9]+ weighted A[*] runs, w = 1 found nothing better[)]"
                   -P ${_expect})
  add_test(NAME asymov_task_memory_limit_exit_code
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=21
                   "-DARGS=plan|${_gripper}|--memory-limit|1"
                   "-DMATCH=memory limit reached: [0-9]+ MiB resident, limit 1 MiB" -P ${_expect})
  add_test(NAME asymov_task_time_limit_exit_code
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:asymov-task> -DEXPECT=20
                   "-DARGS=plan|${_ipc}/blocks/domain.pddl|${_ipc}/blocks/probBLOCKS-14-0.pddl|--time-limit|0.001"
                   -P ${_expect})
endif()
