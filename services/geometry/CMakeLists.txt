# asymov::geometry — scene model and YAML loader, FCL collision world (robots, objects, composed
# bodies, conditional obstacles), OctoMap and mesh geometry.
add_library(asymov_geometry
  src/scene.cpp
  src/scene_loader.cpp
  src/scene_files.cpp
  src/yaml_reader.cpp
  src/hash.cpp
  src/mesh_reader.cpp
  src/fcl_shapes.cpp
  src/collision_world.cpp
  src/fcl_collision_world.cpp
  src/prism_distance.cpp
  src/urdf_robot.cpp
  src/octomap_builder.cpp
)
add_library(asymov::geometry ALIAS asymov_geometry)
target_include_directories(asymov_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
asymov_install_library(asymov_geometry geometry ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asymov_geometry
  PUBLIC asymov::core fcl octomap octomath
  PRIVATE asymov::warnings yaml-cpp)

# Meshes through assimp and URDF robots through urdfdom (Debian: libassimp-dev, liburdfdom-dev; see
# deploy/install-deps.sh). Without assimp a built-in STL/OBJ reader is used.
# Both are optional so that the tree still configures without them (URDF robots are then refused
# with a clear error).
find_package(assimp QUIET)
if(assimp_FOUND)
  target_link_libraries(asymov_geometry PRIVATE assimp::assimp)
  target_compile_definitions(asymov_geometry PRIVATE ASYMOV_HAVE_ASSIMP=1)
else()
  message(STATUS "asymov geometry: assimp not found, meshes read by the built-in STL/OBJ reader")
endif()
set(ASYMOV_WITH_ASSIMP ${assimp_FOUND} CACHE INTERNAL "asymov::geometry links assimp")
find_package(urdfdom QUIET)
if(urdfdom_FOUND)
  target_link_libraries(asymov_geometry PRIVATE urdfdom::urdfdom_model)
  target_compile_definitions(asymov_geometry PRIVATE ASYMOV_HAVE_URDFDOM=1)
else()
  message(STATUS "asymov geometry: urdfdom not found, URDF robots are not available")
endif()
set(ASYMOV_WITH_URDFDOM ${urdfdom_FOUND} CACHE INTERNAL "asymov::geometry links urdfdom")

# asymov-scene-octomap: writes the OctoMap of a scene's obstacles (for benchmark B7).
add_executable(asymov_scene_octomap tools/scene_octomap_main.cpp)
set_target_properties(asymov_scene_octomap PROPERTIES OUTPUT_NAME asymov-scene-octomap)
target_link_libraries(asymov_scene_octomap PRIVATE asymov::geometry asymov::warnings CLI11::CLI11)
install(TARGETS asymov_scene_octomap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

if(ASYMOV_BUILD_TESTS)
  add_executable(geometry_test
    test/scene_loader_test.cpp
    test/collision_world_test.cpp
    test/octree_test.cpp
    test/b1_scene_test.cpp
    test/b5_scene_test.cpp
    test/mesh_urdf_test.cpp
    test/prism_distance_test.cpp
    test/scene_files_test.cpp
  )
  target_link_libraries(geometry_test PRIVATE asymov::geometry asymov::warnings GTest::gtest_main)
  target_include_directories(geometry_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # prism_distance.h
  target_compile_definitions(geometry_test PRIVATE ASYMOV_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../problems")
  gtest_discover_tests(geometry_test)
endif()

if(ASYMOV_BUILD_BENCHMARKS)
  add_executable(geometry_benchmark benchmark/geometry_benchmark.cpp)
  target_link_libraries(geometry_benchmark PRIVATE asymov::geometry asymov::warnings benchmark::benchmark)
  target_compile_definitions(geometry_benchmark PRIVATE ASYMOV_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../problems")
endif()
