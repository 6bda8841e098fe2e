find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED) # compare, play and stress print --json with it
# Every command lives in its own file and registers itself (command.hpp), so adding a command
# is adding a file.
file(GLOB UMIROPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(umirope_cli ${UMIROPE_CLI_SOURCES})
set_target_properties(umirope_cli PROPERTIES OUTPUT_NAME umirope)
target_link_libraries(umirope_cli PRIVATE umirope::umirope umirope_tools umirope_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib umirope_render umirope_game umirope_render_game)
  if(TARGET ${lib})
    target_link_libraries(umirope_cli PRIVATE ${lib})
  endif()
endforeach()
