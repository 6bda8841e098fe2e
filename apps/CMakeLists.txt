# The command and the window, each behind its option (see the top-level CMakeLists.txt).
if(UMIROPE_BUILD_TOOLS)
  add_subdirectory(cli)
endif()
if(UMIROPE_BUILD_DEMO)
  add_subdirectory(demo)
endif()
