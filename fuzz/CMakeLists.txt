# libFuzzer targets for every reader of untrusted text: a separate build, made with clang so that
# the main build stays with g++:
#   CXX=clang++-14 cmake -S fuzz -B build-fuzz && cmake --build build-fuzz -j2
#   build-fuzz/fuzz_ascii_map fuzz/corpus/ascii_map -max_total_time=60
# (`make fuzz` does both for every target). Each target compiles the library sources it needs
# with -fsanitize=fuzzer,address,undefined, so a crash, an out-of-bounds read, a leak or any
# undefined behaviour in a reader stops the fuzzer with the input that caused it.
cmake_minimum_required(VERSION 3.25)
project(umirope_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with CXX=clang++-14")
endif()

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The rope library and its tools (toolkit/), instrumented (coverage for the fuzzer, ASan and
# UBSan for the checks).
file(GLOB LIB_SOURCES CONFIGURE_DEPENDS ${ROOT}/src/*.cpp ${ROOT}/toolkit/src/*.cpp)
add_library(umirope_fuzzlib STATIC ${LIB_SOURCES})
target_include_directories(umirope_fuzzlib PUBLIC ${ROOT}/include ${ROOT}/toolkit/include)
target_compile_options(umirope_fuzzlib PUBLIC -ffp-contract=off -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(umirope_fuzzlib PUBLIC -fsanitize=address,undefined)

function(umirope_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} umirope_fuzzlib)
  target_compile_options(${name} PRIVATE ${FUZZ_FLAGS} -Wall -Wextra -Wpedantic)
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
endfunction()

umirope_fuzzer(fuzz_ascii_map)
umirope_fuzzer(fuzz_path)

# The wrap's geometry, judged by the exact checker of the tests (GMP rationals), when GMP is there.
find_path(GMPXX_INCLUDE_DIR gmpxx.h)
find_library(GMP_LIBRARY gmp)
find_library(GMPXX_LIBRARY gmpxx)
if(GMPXX_INCLUDE_DIR AND GMP_LIBRARY AND GMPXX_LIBRARY)
  umirope_fuzzer(fuzz_geometry ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  target_sources(fuzz_geometry PRIVATE ${ROOT}/tests/checkers/exact_check.cpp)
  target_include_directories(fuzz_geometry PRIVATE ${ROOT}/tests)
  target_include_directories(fuzz_geometry SYSTEM PRIVATE ${GMPXX_INCLUDE_DIR})
else()
  message(STATUS "fuzz_geometry: not built (GMP not found: install libgmp-dev)")
endif()

# The game's readers (Tiled JSON and ASCII levels, replays), when the game layer is there.
find_package(nlohmann_json 3 CONFIG QUIET)
if(EXISTS ${ROOT}/game/include/umirope_game/level.hpp AND nlohmann_json_FOUND)
  file(GLOB GAME_SOURCES CONFIGURE_DEPENDS ${ROOT}/game/src/*.cpp)
  add_library(umirope_fuzzgame STATIC ${GAME_SOURCES})
  target_include_directories(umirope_fuzzgame PUBLIC ${ROOT}/game/include)
  target_link_libraries(umirope_fuzzgame PUBLIC umirope_fuzzlib PRIVATE nlohmann_json::nlohmann_json)
  umirope_fuzzer(fuzz_tiled umirope_fuzzgame)
  umirope_fuzzer(fuzz_ascii_level umirope_fuzzgame)
  umirope_fuzzer(fuzz_replay umirope_fuzzgame)
endif()

# Snapshots, when snapshot.hpp exists.
if(EXISTS ${ROOT}/include/umirope/snapshot.hpp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_snapshot.cpp)
  umirope_fuzzer(fuzz_snapshot)
endif()
