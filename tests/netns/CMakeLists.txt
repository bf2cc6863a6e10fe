# Three hosts as network namespaces (root only; skipped otherwise): coordinator + discovery server on
# one, a roadmap worker on each of the others, UDP only; plans B1 across them and validates the plan.
if(TARGET asymov-coordinator)
  add_test(NAME netns.TeamAcrossThreeNamespaces
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_team_test.sh $<TARGET_FILE_DIR:asymov>
                   ${CMAKE_SOURCE_DIR}/problems/b1/scene.yaml ${CMAKE_SOURCE_DIR}/problems/b1/domain.pddl
                   ${CMAKE_SOURCE_DIR}/problems/b1/problem.pddl 1)
  set_tests_properties(netns.TeamAcrossThreeNamespaces PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 240 RUN_SERIAL TRUE LABELS "distributed;netns")
endif()
