# umirope_render: drawing shared by the demo window and the headless picture output. Draws onto
# SDL2 software surfaces (no display needed) and writes PNG with stb_image_write.
find_package(SDL2 REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED) # the rope traces' JSON (traceJson), header-only
# Debian's libstb-dev ships the stb implementations compiled into libstb.a (stb_image,
# stb_image_write, ...), so nobody in this project defines STB_*_IMPLEMENTATION: link this target.
find_library(UMIROPE_STB_LIBRARY NAMES stb REQUIRED)
find_path(UMIROPE_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

file(GLOB UMIROPE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(umirope_render STATIC ${UMIROPE_RENDER_SOURCES})
add_library(umirope::render ALIAS umirope_render)
target_include_directories(umirope_render
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${UMIROPE_STB_INCLUDE_DIR})
target_link_libraries(umirope_render
  PUBLIC umirope::umirope umirope_tools SDL2::SDL2 ${UMIROPE_STB_LIBRARY} m
  PRIVATE umirope_warnings nlohmann_json::nlohmann_json)

# umirope_render_game: the game (umirope_game) drawn, for the window's scene 3, `umirope render 3`
# and `umirope play --png/--gif`: the tileset (levels/tiles.png, compiled in), the sea, the goal
# door, the sprites and the playable scene. Its own library so that umirope_render stays free of
# the game layer; built whenever the game layer is (UMIROPE_BUILD_GAME).
if(TARGET umirope_game)
  set(UMIROPE_TILES_CPP ${CMAKE_CURRENT_BINARY_DIR}/tiles_png.cpp)
  add_custom_command(OUTPUT ${UMIROPE_TILES_CPP}
    COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/levels/tiles.png -DOUT=${UMIROPE_TILES_CPP}
            -DNAME=kTilesPng -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/levels/tiles.png ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    COMMENT "Compiling in levels/tiles.png"
    VERBATIM)
  file(GLOB UMIROPE_RENDER_GAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/game/*.cpp)
  add_library(umirope_render_game STATIC ${UMIROPE_RENDER_GAME_SOURCES} ${UMIROPE_TILES_CPP})
  target_link_libraries(umirope_render_game PUBLIC umirope_render umirope_game PRIVATE umirope_warnings)
  target_compile_definitions(umirope_render_game PRIVATE UMIROPE_LEVELS_DIR="${PROJECT_SOURCE_DIR}/levels")
endif()
