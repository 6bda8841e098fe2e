# Builds tests/hash/fixed_hash.cpp with g++ and clang++ at -O0 and -O2 and checks that all four
# print the same fixed-point hash, equal to the committed one (issue 6). Run by ctest:
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<dir> -P compare_compilers.cmake
find_program(GXX NAMES g++ REQUIRED)
find_program(CLANGXX NAMES clang++ clang++-14 REQUIRED)
file(MAKE_DIRECTORY ${WORK_DIR})
set(SOURCES ${SOURCE_DIR}/tests/hash/fixed_hash.cpp ${SOURCE_DIR}/src/fixed.cpp ${SOURCE_DIR}/src/tilemap.cpp
    ${SOURCE_DIR}/src/read_file.cpp ${SOURCE_DIR}/src/world_id.cpp)
set(first "")
foreach(cxx ${GXX} ${CLANGXX})
  get_filename_component(name ${cxx} NAME)
  foreach(opt -O0 -O2)
    set(exe ${WORK_DIR}/fixed_hash_${name}${opt})
    execute_process(COMMAND ${cxx} -std=c++20 ${opt} -ffp-contract=off -Wall -Wextra -Wpedantic
                            -I${SOURCE_DIR}/include -I${SOURCE_DIR}/toolkit/include -I${SOURCE_DIR}/tests ${SOURCES} -o ${exe}
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${name} ${opt} failed to build fixed_hash:\n${err}")
    endif()
    execute_process(COMMAND ${exe} RESULT_VARIABLE rc OUTPUT_VARIABLE out OUTPUT_STRIP_TRAILING_WHITESPACE)
    message(STATUS "${name} ${opt}: ${out}")
    if(first STREQUAL "")
      set(first ${out})
    elseif(NOT out STREQUAL first)
      message(FATAL_ERROR "fixed-point hash differs: ${name} ${opt} printed ${out}, the first build ${first}")
    endif()
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${name} ${opt}: hash ${out} is not the committed kFixedHash (tests/support/determinism_scene.hpp)")
    endif()
  endforeach()
endforeach()
