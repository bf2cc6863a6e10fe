# The plan viewer (asymov view) in a real headless browser: Debian's chromium loads the page, the
# test reads back the poses it shows at chosen times, drives the slider and play, and keeps a
# screenshot (build/tests/viewer/artifacts). deploy/install-deps.sh installs chromium.
find_program(CHROMIUM NAMES chromium chromium-browser)
if(NOT CHROMIUM)
  set(CHROMIUM chromium)  # the test then fails saying how to install it
endif()
add_test(NAME viewer.PlanViewerShowsThePlanInChromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:asymov> ${PROJECT_SOURCE_DIR}/problems/b1
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts ${CHROMIUM})
set_tests_properties(viewer.PlanViewerShowsThePlanInChromium PROPERTIES TIMEOUT 300 LABELS "viewer")
