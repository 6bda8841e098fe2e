cmake_minimum_required(VERSION 3.25)
project(swing LANGUAGES CXX)

include(FetchContent)
set(UMIROPE_BUILD_GAME OFF)  # the rope alone: no umirope::game, so no nlohmann-json needed
FetchContent_Declare(umirope
  GIT_REPOSITORY https://git.example.org/your-mirror/umirope.git
  GIT_TAG        v0.2.0)
FetchContent_MakeAvailable(umirope)

add_executable(swing swing.cpp)
target_link_libraries(swing PRIVATE umirope::umirope)
