# nlohmann-json for the WebAssembly build. The library is header-only, but Debian's CMake
# package names /usr/include as its include directory, and /usr/include on an emscripten
# include path would hide the sysroot's C headers (stdio.h, math.h) behind glibc's. So
# web/CMakeLists.txt links only /usr/include/nlohmann into a directory of its own
# (UMIROPE_WEB_STAGE_INCLUDE), and game/'s find_package(nlohmann_json 3 CONFIG) finds this
# file, which names that directory.
if(NOT TARGET nlohmann_json::nlohmann_json)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${UMIROPE_WEB_STAGE_INCLUDE}")
endif()
set(nlohmann_json_FOUND TRUE)
