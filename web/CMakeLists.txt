# The WebAssembly build of the demo and the game (make web): configured with emscripten
# (emcmake cmake -S web -B build-web), it builds build-web/site/, static files that any web
# server can serve: the pages, their JS, umirope.js + umirope.wasm, and the shipped levels and
# replays. See web/README.md.
#
# The libraries come from the top-level project as a subproject (umirope::umirope with its
# -ffp-contract=off, umirope::game); render/'s drawing and the game's (render/game) are compiled
# here, against web/sdl_shim/SDL.h instead of SDL2 (render/'s canvas keeps its pixels in an
# SDL_Surface, and nothing else of SDL is drawn on).
cmake_minimum_required(VERSION 3.25)
project(umirope_web LANGUAGES CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is built with emscripten: emcmake cmake -S web -B build-web (or make web)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# -O2 rather than -O3: the same speed here and a smaller .wasm.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
get_filename_component(UMIROPE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# Debian's header-only libraries (nlohmann-json; stb, below) go on the include path one
# directory each, linked into build-web/stage/include: /usr/include itself would hide the
# sysroot's C headers (stdio.h, math.h) behind glibc's. nlohmann-json is found through
# web/cmake/nlohmann_jsonConfig.cmake.
set(UMIROPE_WEB_STAGE_INCLUDE ${CMAKE_BINARY_DIR}/stage/include)
file(MAKE_DIRECTORY ${UMIROPE_WEB_STAGE_INCLUDE})
find_path(UMIROPE_WEB_NLOHMANN_PARENT nlohmann/json.hpp PATHS /usr/include /usr/local/include
  NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
file(CREATE_LINK ${UMIROPE_WEB_NLOHMANN_PARENT}/nlohmann ${UMIROPE_WEB_STAGE_INCLUDE}/nlohmann SYMBOLIC)
set(nlohmann_json_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# libc++ 13 (emscripten 3.1.6) has no std::bit_cast and no std::from_chars for floating point;
# every file gets them from web/compat/charconv_float.hpp.
string(APPEND CMAKE_CXX_FLAGS " -include ${CMAKE_CURRENT_SOURCE_DIR}/compat/charconv_float.hpp")
# C++ exceptions on (emscripten's default compiles try/catch away): game/src/level.cpp catches
# nlohmann-json's parse errors and turns them into messages, as natively. It costs about 150 kB
# of .wasm.
string(APPEND CMAKE_CXX_FLAGS " -fexceptions")
string(APPEND CMAKE_EXE_LINKER_FLAGS " -fexceptions")

set(UMIROPE_BUILD_GAME ON)
add_subdirectory(${UMIROPE_ROOT} umirope)

# Warnings as the top-level project gives its own targets.
add_library(umirope_web_warnings INTERFACE)
target_compile_options(umirope_web_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(UMIROPE_WERROR)
  target_compile_options(umirope_web_warnings INTERFACE -Werror)
endif()

# toolkit/ (umirope_tools): the compare experiment, the chain and spring of the scenes. The top
# level adds it only with the apps, tests or benchmarks, so it is compiled here.
file(GLOB UMIROPE_WEB_TOOLS_SOURCES CONFIGURE_DEPENDS ${UMIROPE_ROOT}/toolkit/src/*.cpp)
add_library(umirope_web_tools STATIC ${UMIROPE_WEB_TOOLS_SOURCES})
target_include_directories(umirope_web_tools PUBLIC ${UMIROPE_ROOT}/toolkit/include)
target_link_libraries(umirope_web_tools PUBLIC umirope::umirope PRIVATE umirope_web_warnings)

# render/: every drawing file but png.cpp (stb_image_write and SDL's format conversion: the
# page shows pixels, it writes no files), and render/game, the game drawn (scene 3, as natively
# in umirope_render_game), with levels/tiles.png compiled in as render/CMakeLists.txt does.
file(GLOB UMIROPE_WEB_RENDER_SOURCES CONFIGURE_DEPENDS
  ${UMIROPE_ROOT}/render/src/*.cpp ${UMIROPE_ROOT}/render/game/*.cpp)
list(FILTER UMIROPE_WEB_RENDER_SOURCES EXCLUDE REGEX "/png\\.cpp$")
set(UMIROPE_WEB_TILES_CPP ${CMAKE_CURRENT_BINARY_DIR}/tiles_png.cpp)
add_custom_command(OUTPUT ${UMIROPE_WEB_TILES_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${UMIROPE_ROOT}/levels/tiles.png -DOUT=${UMIROPE_WEB_TILES_CPP}
          -DNAME=kTilesPng -P ${UMIROPE_ROOT}/render/embed_file.cmake
  DEPENDS ${UMIROPE_ROOT}/levels/tiles.png ${UMIROPE_ROOT}/render/embed_file.cmake
  COMMENT "Compiling in levels/tiles.png"
  VERBATIM)
# stb_image decodes the tileset (render/src/canvas.cpp includes <stb/stb_image.h>); natively
# Debian's libstb.a holds its code, here src/stb_image.cpp compiles it. /usr/include/stb is
# linked into the staging directory (see nlohmann-json above).
find_path(UMIROPE_WEB_STB_PARENT stb/stb_image.h PATHS /usr/include /usr/local/include
  NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
file(CREATE_LINK ${UMIROPE_WEB_STB_PARENT}/stb ${UMIROPE_WEB_STAGE_INCLUDE}/stb SYMBOLIC)
add_library(umirope_web_render STATIC ${UMIROPE_WEB_RENDER_SOURCES} ${UMIROPE_WEB_TILES_CPP} src/stb_image.cpp)
target_include_directories(umirope_web_render BEFORE
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sdl_shim ${UMIROPE_ROOT}/render/include
  PRIVATE ${UMIROPE_WEB_STAGE_INCLUDE})
target_compile_definitions(umirope_web_render PRIVATE UMIROPE_LEVELS_DIR="/levels")
target_link_libraries(umirope_web_render PUBLIC umirope::umirope umirope::game umirope_web_tools
  PRIVATE umirope_web_warnings)
set_source_files_properties(src/stb_image.cpp PROPERTIES COMPILE_OPTIONS "-w")

# The module the page loads: build-web/site/umirope.js and umirope.wasm.
add_executable(umirope_web src/umirope_web.cpp src/play_text.cpp src/touch_buttons.cpp)
target_link_libraries(umirope_web PRIVATE umirope_web_render umirope_web_warnings)
target_include_directories(umirope_web PRIVATE ${UMIROPE_WEB_STAGE_INCLUDE}) # nlohmann-json: the buttons' JSON
set_target_properties(umirope_web PROPERTIES OUTPUT_NAME umirope SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site)
target_link_options(umirope_web PRIVATE
  -sMODULARIZE=1 -sEXPORT_NAME=createUmiropeModule -sENVIRONMENT=web
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1
  "-sEXPORTED_RUNTIME_METHODS=['FS','ccall','cwrap','UTF8ToString']")

# The static part of the site: the pages, their JS and CSS, the levels and the replays, and
# levels/index.json listing them (web/cmake/site.cmake; run on every build, it copies only
# what changed).
add_custom_target(umirope_web_site ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${UMIROPE_ROOT} -DOUT=${CMAKE_BINARY_DIR}/site
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/site.cmake
  COMMENT "Copying the pages, levels and replays into ${CMAKE_BINARY_DIR}/site"
  VERBATIM)
