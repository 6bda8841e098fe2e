# umirope::game, the gameplay layer (player, lure, elastic rope, levels, replays): its own
# library so that the rope library stays free of game code. Its headers need only the core;
# reading Tiled levels uses nlohmann-json (header-only) inside game/src, so it is needed to build
# umirope::game and not by the programs that link it, nor by the installed package.
find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "umirope::game reads Tiled levels with nlohmann-json 3, which was not found: install it "
                      "(Debian: nlohmann-json3-dev) or point CMAKE_PREFIX_PATH at it, or configure with "
                      "-DUMIROPE_BUILD_GAME=OFF to build the rope library alone")
endif()
file(GLOB UMIROPE_GAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB UMIROPE_GAME_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/umirope_game/*.hpp)
add_library(umirope_game ${UMIROPE_GAME_SOURCES})
add_library(umirope::game ALIAS umirope_game)
target_sources(umirope_game PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
  FILES ${UMIROPE_GAME_HEADERS})
target_link_libraries(umirope_game
  PUBLIC umirope::umirope
  PRIVATE $<BUILD_INTERFACE:umirope_warnings> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(umirope_game PROPERTIES EXPORT_NAME game)
