find_package(GTest REQUIRED)
include(GoogleTest)
# One test binary; each file holds the tests of one concept, in the folder of its area
# (CONTRIBUTING.md). It links the render and game libraries too (both are built whenever the
# project is top level). checkers/ holds the exact GMP checker and the checkers' own tests;
# support/ the shared harness. A new folder is added to this list.
set(UMIROPE_TEST_DIRS checkers support wrap collide certificates boxes world numbers game cli render docs)
set(UMIROPE_TEST_SOURCES "")
foreach(dir ${UMIROPE_TEST_DIRS})
  file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(APPEND UMIROPE_TEST_SOURCES ${found})
endforeach()
add_executable(umirope-tests ${UMIROPE_TEST_SOURCES})
target_link_libraries(umirope-tests PRIVATE umirope::umirope umirope_tools umirope_warnings GTest::gtest GTest::gtest_main)
foreach(lib umirope_render umirope_game umirope_render_game)
  if(TARGET ${lib})
    target_link_libraries(umirope-tests PRIVATE ${lib})
  endif()
endforeach()
# Tests include the shared harness as "support/..." from any folder below tests/.
target_include_directories(umirope-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(umirope-tests PRIVATE
  UMIROPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  UMIROPE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# The exact reference checker (checkers/exact_check.cpp) computes with GMP rationals: the test binary
# alone links GMP, never the library.
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
target_include_directories(umirope-tests SYSTEM PRIVATE ${GMPXX_INCLUDE_DIR})
target_link_libraries(umirope-tests PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
# Suites whose name ends in "Slow" (the long stress and property sweeps) carry the ctest label
# `slow`: `make test` leaves them out (ctest -LE slow), `make test-slow` runs them alone.
gtest_discover_tests(umirope-tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*" PROPERTIES TIMEOUT 600)
gtest_discover_tests(umirope-tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*" PROPERTIES TIMEOUT 1800 LABELS slow)
# Fixed point must give the same bits with g++ and clang++ at -O0 and -O2 (issue 6).
add_test(NAME FixedHash.SameAcrossCompilersAndOptimisation
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/fixed-hash
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/hash/compare_compilers.cmake)
set_tests_properties(FixedHash.SameAcrossCompilersAndOptimisation PROPERTIES TIMEOUT 600)
# An ignored Result or Status does not compile under -Werror (issue 14): the compiler is run on
# tests/compile_fail/ignored_result.cpp, which must fail as is and compile with its results used.
foreach(case Ignored Used)
  set(extra "")
  if(case STREQUAL "Used")
    set(extra "-DUMIROPE_USE_RESULTS")
  endif()
  add_test(NAME NoDiscard.${case}ResultCompiles
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -Wall -Wextra -Werror -fsyntax-only ${extra}
                   -I${CMAKE_SOURCE_DIR}/include -I${CMAKE_BINARY_DIR}/include
                   ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/ignored_result.cpp)
endforeach()
set_tests_properties(NoDiscard.IgnoredResultCompiles PROPERTIES WILL_FAIL TRUE)
# The public surface carries no algorithm (issue 33): a file that includes world.hpp or rope.hpp
# compiles no collision, wrap, certificate or box-step header (support/include_graph.cmake).
add_test(NAME PublicSurface.WorldHppCompilesNoAlgorithmHeader
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE_DIR=${CMAKE_SOURCE_DIR}/include
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/include-graph -P ${CMAKE_CURRENT_SOURCE_DIR}/support/include_graph.cmake)
