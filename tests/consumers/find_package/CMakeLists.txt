cmake_minimum_required(VERSION 3.25)
project(swing LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)  # your game's standard; umirope::umirope raises its users to C++20

find_package(umirope 0.2 REQUIRED)

add_executable(swing swing.cpp)
target_link_libraries(swing PRIVATE umirope::umirope)
