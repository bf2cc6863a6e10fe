# deploy/ end to end: launch.sh starts a team that plans and stops cleanly on SIGINT; the systemd
# units' command lines start the real processes as the service user, notify systemd and plan; a short
# soak and chaos run (deploy/soak.sh) checks every answer while workers are killed, paused, stopped and
# the coordinator is paused once.
if(TARGET asymov-coordinator)
  add_test(NAME deploy.LaunchScriptTeamPlansAndStops
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:asymov>
                   ${CMAKE_SOURCE_DIR}/problems/b5 211)
  add_test(NAME deploy.LaunchScriptSecureTeamPlans
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:asymov>
                   ${CMAKE_SOURCE_DIR}/problems/b5 215 --security)
  add_test(NAME deploy.LaunchScriptRestartsADeadWorkerAndStopsOnSigint
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch_supervision_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:asymov>
                   ${CMAKE_SOURCE_DIR}/problems/b5 213)
  add_executable(notify_socket_listener notify_socket_listener.cpp)
  target_link_libraries(notify_socket_listener PRIVATE asymov::warnings)
  add_test(NAME deploy.SystemdUnitsStartTheRealProcesses
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:asymov> 212
                   $<TARGET_FILE:notify_socket_listener>)
  set_tests_properties(deploy.LaunchScriptTeamPlansAndStops deploy.LaunchScriptSecureTeamPlans
                       deploy.LaunchScriptRestartsADeadWorkerAndStopsOnSigint
                       deploy.SystemdUnitsStartTheRealProcesses
                       PROPERTIES TIMEOUT 180 LABELS "distributed;deploy")
  add_test(NAME deploy.SoakWithChaosAnswersEveryRequest
           COMMAND ${CMAKE_SOURCE_DIR}/deploy/soak.sh --duration 90 --requests 30 --clients 3 --workers 2
                   --chaos-min 8 --chaos-max 14 --pause-coordinator-at 45 --domain 214 --transport udp-only
                   --bin $<TARGET_FILE_DIR:asymov> --out ${CMAKE_CURRENT_BINARY_DIR}/soak)
  set_tests_properties(deploy.SoakWithChaosAnswersEveryRequest
                       PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE LABELS "distributed;deploy")
endif()
