# DDS Security with real processes: a keystore from deploy/security/make-ca.sh, a secure team that
# plans B1, and the break-in attempts (no certificates, a worker's permissions sending requests, a
# tampered permissions file, an expired certificate).
find_program(OPENSSL openssl REQUIRED)  # make-ca.sh
add_executable(security_test security_test.cpp)
target_include_directories(security_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)
target_link_libraries(security_test PRIVATE asymov::roadmap_rpc asymov::transport nlohmann_json::nlohmann_json
                      asymov::warnings GTest::gtest_main)
target_compile_definitions(security_test PRIVATE
  ROADMAP_WORKER_BIN="$<TARGET_FILE:asymov-roadmap-worker>"
  COORDINATOR_BIN="$<TARGET_FILE:asymov-coordinator>"
  TASK_WORKER_BIN="$<TARGET_FILE:asymov-task-worker>"
  ASYMOV_BIN="$<TARGET_FILE:asymov>"
  MAKE_CA="${PROJECT_SOURCE_DIR}/deploy/security/make-ca.sh"
  ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
add_dependencies(security_test asymov-roadmap-worker asymov-task-worker asymov-coordinator asymov)
gtest_discover_tests(security_test PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE LABELS "security;multiprocess")
