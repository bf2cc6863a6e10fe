# Properties of the repository itself: nothing points outside the clone.
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  add_test(NAME repo.NoPathOutsideTheRepository
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/self_contained_test.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties(repo.NoPathOutsideTheRepository PROPERTIES LABELS "repo")
endif()
