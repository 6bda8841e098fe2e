cmake_minimum_required(VERSION 3.25)
project(player LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(umirope 0.2 REQUIRED)

add_executable(player player.cpp)
target_link_libraries(player PRIVATE umirope::umirope)
