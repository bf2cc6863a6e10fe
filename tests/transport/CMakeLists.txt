# Multi-process transport tests (transport_test_peer started as real separate processes) and the
# transport_bench micro-benchmark (not a ctest: run build/bin/transport_bench).
add_executable(transport_test_peer transport_test_peer.cpp)
target_link_libraries(transport_test_peer PRIVATE asymov::transport CLI11::CLI11 asymov::warnings)

find_program(FAST_DISCOVERY_SERVER fast-discovery-server REQUIRED)  # Debian fastdds-tools

add_executable(transport_multiprocess_test multi_process_test.cpp)
target_link_libraries(transport_multiprocess_test PRIVATE asymov::transport asymov::warnings GTest::gtest_main)
target_compile_definitions(transport_multiprocess_test PRIVATE
  TRANSPORT_TEST_PEER="$<TARGET_FILE:transport_test_peer>"
  FAST_DISCOVERY_SERVER="${FAST_DISCOVERY_SERVER}")
add_dependencies(transport_multiprocess_test transport_test_peer)
gtest_discover_tests(transport_multiprocess_test PROPERTIES TIMEOUT 120 LABELS "transport;multiprocess")

add_executable(transport_bench transport_bench.cpp)
target_link_libraries(transport_bench PRIVATE asymov::transport CLI11::CLI11 asymov::warnings)
target_compile_definitions(transport_bench PRIVATE MAKE_CA="${PROJECT_SOURCE_DIR}/deploy/security/make-ca.sh")
