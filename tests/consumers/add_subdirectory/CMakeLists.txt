cmake_minimum_required(VERSION 3.25)
project(mygame LANGUAGES CXX)

add_subdirectory(third_party/umirope)

add_executable(mygame mygame.cpp)
target_link_libraries(mygame PRIVATE umirope::umirope umirope::game)
