# umirope-demo: the SDL2 window. Scenes, drawing and scripts come from umirope_render, so the
# window and `umirope render` show exactly the same thing. Where the game library is built the
# window's scene 3 is the playable game.
if(NOT TARGET umirope_render)
  message(STATUS "umirope-demo: skipped (no umirope_render)")
  return()
endif()
find_package(SDL2 REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED) # the screenshot's JSON sidecar
add_executable(umirope-demo main.cpp)
target_link_libraries(umirope-demo PRIVATE umirope_render umirope::umirope SDL2::SDL2 umirope_warnings
                                           nlohmann_json::nlohmann_json)
if(TARGET umirope_render_game)
  target_link_libraries(umirope-demo PRIVATE umirope_render_game)
  target_compile_definitions(umirope-demo PRIVATE UMIROPE_DEMO_GAME=1)
else()
  target_compile_definitions(umirope-demo PRIVATE UMIROPE_DEMO_GAME=0)
endif()
