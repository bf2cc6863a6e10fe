# asymov::plan — the plan model (JSON file, SVG picture, HTML viewer) and its independent validator.
# The viewer page is written in src/viewer_page.html and embedded as a string at configure time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer_page.html ASYMOV_VIEWER_PAGE)
configure_file(src/viewer_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer_page.html)
add_library(asymov_plan
  src/plan_file.cpp
  src/plan_json.cpp
  src/plan_svg.cpp
  src/plan_drawing.cpp
  src/plan_viewer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp
  src/gantt_strip.cpp
  src/trajectory.cpp
  src/fcl_body.cpp
  src/fact_timeline.cpp
  src/world_timeline.cpp
  src/motion_limits.cpp
  src/plan_validator.cpp
  src/plan_builder.cpp
)
add_library(asymov::plan ALIAS asymov_plan)
target_include_directories(asymov_plan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(asymov_plan
  PUBLIC asymov::core nlohmann_json::nlohmann_json
  PRIVATE asymov::warnings fcl octomap)
# Pose2/Shape are header-only parts of asymov::geometry; the validator deliberately does not use its
# CollisionWorld (it builds its own FCL objects), so only the headers are needed, not the library.
target_include_directories(asymov_plan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/services/geometry/include>)
# Symbolic validity and the facts behind conditional obstacles come from asymov::symbolic.
if(TARGET asymov::symbolic)
  target_link_libraries(asymov_plan PRIVATE asymov::symbolic)
  target_compile_definitions(asymov_plan PRIVATE ASYMOV_PLAN_HAVE_SYMBOLIC=1)
  target_sources(asymov_plan PRIVATE src/plan_steps.cpp src/action_kind_check.cpp src/symbolic_place_check.cpp
                                     src/causal_order_check.cpp)
endif()
# The plan's world is compared with its scene file (asymov::geometry's loader; the validator's
# collision checks still use its own FCL objects).
if(TARGET asymov::geometry)
  target_link_libraries(asymov_plan PRIVATE asymov::geometry)
  target_compile_definitions(asymov_plan PRIVATE ASYMOV_PLAN_HAVE_SCENE=1)
  target_sources(asymov_plan PRIVATE src/world_match.cpp)
endif()
asymov_install_library(asymov_plan plan ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(ASYMOV_BUILD_TESTS)
  add_executable(plan_test
    test/plan_fixture.cpp
    test/plan_json_test.cpp
    test/plan_svg_test.cpp
    test/plan_viewer_test.cpp
    test/trajectory_test.cpp
    test/plan_validator_test.cpp
    test/plan_file_shapes_test.cpp
    test/plan_limits_json_test.cpp
    test/motion_limits_test.cpp
    test/plan_task_checks_test.cpp
  )
  target_include_directories(plan_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(plan_test PRIVATE asymov::plan asymov::warnings GTest::gtest_main octomap)
  target_compile_options(plan_test PRIVATE ${ASYMOV_REGEX_WARNING_EXCEPTION})  # plan_svg_test.cpp
  target_compile_definitions(plan_test PRIVATE
    ASYMOV_PLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  gtest_discover_tests(plan_test)
  # The validator on the real benchmark scenes (needs asymov::geometry's scene loader).
  if(TARGET asymov::geometry)
    add_executable(plan_scene_test test/plan_scene_test.cpp)
    target_link_libraries(plan_scene_test PRIVATE asymov::plan asymov::geometry asymov::warnings GTest::gtest_main)
    target_compile_definitions(plan_scene_test PRIVATE ASYMOV_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
    gtest_discover_tests(plan_scene_test)
  endif()
endif()

if(ASYMOV_BUILD_BENCHMARKS)
  add_executable(plan_benchmark benchmark/plan_benchmark.cpp test/plan_fixture.cpp)
  target_include_directories(plan_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(plan_benchmark PRIVATE asymov::plan asymov::warnings benchmark::benchmark)
  target_compile_definitions(plan_benchmark PRIVATE
    ASYMOV_PLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
