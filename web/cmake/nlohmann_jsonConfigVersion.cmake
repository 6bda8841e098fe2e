# See nlohmann_jsonConfig.cmake: the headers are Debian's nlohmann-json3-dev (3.x).
set(PACKAGE_VERSION "3")
if(PACKAGE_FIND_VERSION_MAJOR AND NOT PACKAGE_FIND_VERSION_MAJOR STREQUAL "3")
  set(PACKAGE_VERSION_COMPATIBLE FALSE)
else()
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
endif()
