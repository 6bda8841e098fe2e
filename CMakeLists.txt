cmake_minimum_required(VERSION 3.25)
project(umirope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(UMIROPE_WERROR "Treat warnings as errors" OFF)
option(UMIROPE_SANITIZE "Build with ASan and UBSan" OFF)
set(UMIROPE_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings and floating-point rules shared by every target of ours.
add_library(umirope_warnings INTERFACE)
target_compile_options(umirope_warnings INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(UMIROPE_WERROR)
  target_compile_options(umirope_warnings INTERFACE -Werror)
endif()
if(UMIROPE_SANITIZE)
  # float-cast-overflow is not part of g++'s "undefined" (it is of clang's): a double too big
  # for its integer is undefined behaviour all the same.
  target_compile_options(umirope_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(umirope_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

# The library: standard library only.
file(GLOB UMIROPE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(umirope ${UMIROPE_SOURCES})
add_library(umirope::umirope ALIAS umirope)
target_include_directories(umirope PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(umirope PRIVATE -Wall -Wextra -Wpedantic)
target_compile_options(umirope PUBLIC -ffp-contract=off)
target_link_libraries(umirope PRIVATE umirope_warnings)

if(UMIROPE_TOP_LEVEL)
  # Without this ctest finds no tests and `make test` passes vacuously.
  enable_testing()
  foreach(dir render game apps tests bench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
