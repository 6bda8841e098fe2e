# The public surface carries no algorithm: a translation unit that includes world.hpp (what a
# game includes) compiles none of the headers that hold the collision, the wrap, the quiet-move
# certificates or the box step. Run by ctest (tests/CMakeLists.txt):
#   cmake -DCXX=<compiler> -DINCLUDE_DIR=<checkout>/include -DWORK_DIR=<dir> -P include_graph.cmake
# Fails naming each algorithm header the compiler's dependency list (-M) shows.
set(algorithms boxes box_motion certificate clip collide predicates quiet_moves rope_bounds rope_impl stop_face
               world_impl wrap)
file(MAKE_DIRECTORY ${WORK_DIR})
foreach(header world rope)
  set(tu ${WORK_DIR}/includes_${header}.cpp)
  file(WRITE ${tu} "#include \"umirope/${header}.hpp\"\n")
  execute_process(COMMAND ${CXX} -std=c++20 -M -I${INCLUDE_DIR} ${tu} RESULT_VARIABLE rc OUTPUT_VARIABLE deps
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${CXX} -M on a file including umirope/${header}.hpp failed:\n${err}")
  endif()
  set(found "")
  foreach(a ${algorithms})
    if(deps MATCHES "umirope/detail/${a}\\.hpp")
      list(APPEND found detail/${a}.hpp)
    endif()
  endforeach()
  if(found)
    message(FATAL_ERROR "umirope/${header}.hpp compiles algorithm headers: ${found}")
  endif()
  string(REGEX MATCHALL "umirope/[a-z_/]+\\.hpp" seen "${deps}")
  list(REMOVE_DUPLICATES seen)
  list(LENGTH seen n)
  message(STATUS "umirope/${header}.hpp: ${n} umirope headers, none of the algorithms")
endforeach()
