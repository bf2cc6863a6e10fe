# A project of a user's, outside the asymov tree: finds the installed package and plans with it.
cmake_minimum_required(VERSION 3.25)
project(asymov_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(asymov 0.1 CONFIG REQUIRED)
add_executable(plan_with_asymov main.cpp)
target_link_libraries(plan_with_asymov PRIVATE asymov::hybrid asymov::plan asymov::core)
