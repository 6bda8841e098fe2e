# umirope_tools: what the apps, tests, benchmarks and fuzzers use beside the core, and a game
# does not: the independent checker, caves, the stress run, the compare experiment, counted
# scalars, the chain and spring models and the state hash. Never installed; the core
# (umirope::umirope) never includes it.
file(GLOB UMIROPE_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(umirope_tools STATIC ${UMIROPE_TOOLS_SOURCES})
add_library(umirope::tools ALIAS umirope_tools)
target_include_directories(umirope_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umirope_tools PUBLIC umirope::umirope PRIVATE umirope_warnings)
