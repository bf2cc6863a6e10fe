# asymov — a C++ task-and-motion planner for teams of robots (aSyMov, Gravot, Cambon & Alami).
cmake_minimum_required(VERSION 3.25)
project(asymov VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(ASYMOV_WERROR "Treat warnings as errors (on under CI)" OFF)
option(ASYMOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ASYMOV_BUILD_TESTS "Build the test suite" ON)
option(ASYMOV_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ASYMOV_BUILD_FUZZERS "libFuzzer harnesses in tests/fuzz (clang; a build of its own, deploy/fuzz.sh)" OFF)
if(ASYMOV_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ASYMOV_BUILD_FUZZERS needs clang (CXX=clang++): libFuzzer is clang's")
endif()
if(DEFINED ENV{CI})
  set(ASYMOV_WERROR ON)
endif()

include(cmake/AsymovInstall.cmake)
include(cmake/AsymovWarnings.cmake)

# --- Dependencies (all from Debian 12 packages; see deploy/install-deps.sh) ---------------------
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libssl-dev: explains DDS Security refusals (services/transport/src/security.cpp)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# OMPL ships no imported target; wrap it (Debian's OMPL config also names Boost libraries that
# its package does not pull in: link ${OMPL_LIBRARIES}, the OMPL library itself, only).
add_library(asymov_ompl INTERFACE)
add_library(asymov::ompl ALIAS asymov_ompl)
target_include_directories(asymov_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(asymov_ompl INTERFACE ${OMPL_LIBRARIES})
set_target_properties(asymov_ompl PROPERTIES EXPORT_NAME ompl)
install(TARGETS asymov_ompl EXPORT asymov-targets COMPONENT development)

if(ASYMOV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ASYMOV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Directory of the XML QoS profiles, compiled into the transport library as the default of a build
# tree; an installed binary finds them in <prefix>/share/asymov/profiles (asymov/core/data_paths.h).
set(ASYMOV_PROFILES_DIR "${CMAKE_SOURCE_DIR}/deploy/profiles")

add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(task_worker)
add_subdirectory(roadmap_worker)
add_subdirectory(coordinator)
if(ASYMOV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ASYMOV_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# --- Installation: cmake --install build [--prefix P]; deploy/package.sh makes a .deb of it ---------
# Processes, libraries + headers + the CMake package (find_package(asymov CONFIG)), the XML profiles
# (found relative to the installed binaries), the shipped problems, systemd units and docs.
set(ASYMOV_INSTALLED_PROGRAMS asymov asymov-task asymov-roadmap asymov-task-worker asymov-roadmap-worker)
if(TARGET asymov-coordinator)
  list(APPEND ASYMOV_INSTALLED_PROGRAMS asymov-coordinator)
endif()
install(TARGETS ${ASYMOV_INSTALLED_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY deploy/profiles/ DESTINATION ${CMAKE_INSTALL_DATADIR}/asymov/profiles COMPONENT runtime
        FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY problems/ DESTINATION ${CMAKE_INSTALL_DATADIR}/asymov/problems COMPONENT runtime)
install(PROGRAMS deploy/security/make-ca.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/asymov/security COMPONENT runtime)
install(CODE "set(ASYMOV_SYSTEMD_DIR \"${CMAKE_SOURCE_DIR}/deploy/systemd\")
              include(\"${CMAKE_SOURCE_DIR}/cmake/InstallPrefixedFiles.cmake\")" COMPONENT runtime)
install(FILES README.md ARCHITECTURE.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

install(EXPORT asymov-targets NAMESPACE asymov:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/asymov
        COMPONENT development)
configure_package_config_file(cmake/asymovConfig.cmake.in ${CMAKE_BINARY_DIR}/asymovConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/asymov)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/asymovConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/asymovConfig.cmake ${CMAKE_BINARY_DIR}/asymovConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/asymov COMPONENT development)

include(cmake/AsymovPackage.cmake)
