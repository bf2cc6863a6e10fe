# asymov::transport — DDS plumbing: participants from XML profiles, typed publisher/subscriber,
# request/reply (RpcClient/RpcServer), worker presence, shared-memory cleanup.
add_library(asymov_transport
  src/transport_options.cpp
  src/participant.cpp
  src/rpc_types.cpp
  src/rpc_client.cpp
  src/rpc_server.cpp
  src/presence.cpp
  src/shm_cleanup.cpp
  src/shm_participant_id.cpp
  src/guarded_type.cpp
  src/service_main.cpp
  src/systemd_notify.cpp
  src/security.cpp
)
add_library(asymov::transport ALIAS asymov_transport)
target_include_directories(asymov_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_transport
  PUBLIC asymov::core asymov::idl fastrtps fastcdr spdlog::spdlog Threads::Threads
  PRIVATE CLI11::CLI11 OpenSSL::Crypto asymov::warnings)
target_compile_definitions(asymov_transport PRIVATE ASYMOV_PROFILES_DIR="${ASYMOV_PROFILES_DIR}")
target_compile_options(asymov_transport PRIVATE ${ASYMOV_REGEX_WARNING_EXCEPTION})  # shm_cleanup.cpp
asymov_install_library(asymov_transport transport ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(ASYMOV_BUILD_TESTS)
  add_executable(transport_options_test test/transport_options_test.cpp test/shm_cleanup_test.cpp
                                        test/shm_participant_id_test.cpp
                                        test/participant_test.cpp test/malformed_sample_test.cpp
                                        test/security_explain_test.cpp)
  target_compile_definitions(transport_options_test PRIVATE MAKE_CA="${PROJECT_SOURCE_DIR}/deploy/security/make-ca.sh")
  target_link_libraries(transport_options_test PRIVATE asymov::transport asymov::ros2_idl CLI11::CLI11 asymov::warnings
                                                       GTest::gtest_main)
  gtest_discover_tests(transport_options_test)
endif()
