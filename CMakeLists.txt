cmake_minimum_required(VERSION 3.25)
project(umirope
  VERSION 0.2.0
  DESCRIPTION "The rope of Umihara Kawase as a C++20 library"
  LANGUAGES CXX)

# What to build. The apps, tests and benchmarks are built only when umirope is the top-level
# project (as Box2D does); as a subproject (add_subdirectory, FetchContent) only the libraries
# are. With every option OFF the build needs a C++20 compiler and CMake, and looks for no package.
option(UMIROPE_BUILD_TESTS "Build the tests (GoogleTest, Xvfb) and the consumer checks" ${PROJECT_IS_TOP_LEVEL})
option(UMIROPE_BUILD_BENCH "Build umirope-bench (Google Benchmark, Box2D)" ${PROJECT_IS_TOP_LEVEL})
option(UMIROPE_BUILD_DEMO "Build umirope-demo, the SDL2 window (SDL2, stb)" ${PROJECT_IS_TOP_LEVEL})
option(UMIROPE_BUILD_TOOLS "Build the umirope command (CLI11, SDL2, stb)" ${PROJECT_IS_TOP_LEVEL})
option(UMIROPE_BUILD_GAME "Build umirope::game, the gameplay layer (nlohmann-json, at build time only)" ON)
option(UMIROPE_INSTALL "Install umirope::umirope, umirope::game, the CMake package and umirope.pc" ${PROJECT_IS_TOP_LEVEL})
option(UMIROPE_WERROR "Treat warnings as errors" OFF)
option(UMIROPE_SANITIZE "Build with ASan and UBSan" OFF)

if(UMIROPE_BUILD_TOOLS AND NOT UMIROPE_BUILD_GAME)
  message(FATAL_ERROR "UMIROPE_BUILD_TOOLS needs UMIROPE_BUILD_GAME (the command has `umirope play`): "
                      "turn UMIROPE_BUILD_GAME on, or UMIROPE_BUILD_TOOLS off")
endif()
if(UMIROPE_BUILD_TESTS AND NOT (UMIROPE_BUILD_TOOLS AND UMIROPE_BUILD_DEMO AND UMIROPE_BUILD_GAME))
  message(FATAL_ERROR "UMIROPE_BUILD_TESTS needs UMIROPE_BUILD_TOOLS, UMIROPE_BUILD_DEMO and UMIROPE_BUILD_GAME "
                      "(the tests run umirope and umirope-demo and test the game): turn them on, or "
                      "UMIROPE_BUILD_TESTS off")
endif()

# Settings for our own builds only. As a subproject umirope leaves the parent's build type,
# language standard and output directories alone (the core raises its users to C++20 by itself).
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()

# Warnings and sanitizers for every target of ours. An IMPORTED target is seen only in this
# directory and below, so a parent project never sees it; it is linked as $<BUILD_INTERFACE:...>
# so that the installed package does not name it either.
add_library(umirope_warnings INTERFACE IMPORTED)
target_compile_options(umirope_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(UMIROPE_WERROR)
  target_compile_options(umirope_warnings INTERFACE -Werror)
endif()
if(UMIROPE_SANITIZE)
  # float-cast-overflow is not part of g++'s "undefined" (it is of clang's): a double too big
  # for its integer is undefined behaviour all the same.
  target_compile_options(umirope_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(umirope_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

# The library: standard library only. version.hpp is generated from project(VERSION).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/umirope/version.hpp @ONLY)
file(GLOB UMIROPE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
# include/umirope/detail/ holds the rope's template implementation (rope_impl.hpp and what it
# includes), public so that a new scalar or bend store can instantiate the rope without src/.
file(GLOB UMIROPE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/umirope/*.hpp
     ${PROJECT_SOURCE_DIR}/include/umirope/detail/*.hpp)
add_library(umirope ${UMIROPE_SOURCES})
add_library(umirope::umirope ALIAS umirope)
target_sources(umirope PUBLIC FILE_SET HEADERS
  BASE_DIRS ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
  FILES ${UMIROPE_HEADERS} ${PROJECT_BINARY_DIR}/include/umirope/version.hpp)
target_compile_features(umirope PUBLIC cxx_std_20)
# Determinism: no fused multiply-add contraction, in the library and in every target that links
# it. The public headers hold inline float code (Vec2's operators, dot, cross, length, Particle)
# that the library calls out of line; a user's translation unit compiles its own copy, and the
# linker keeps one copy for the whole program, often the user's. Without this flag a clang build
# (contraction is its default) on an FMA machine (any arm64, x86-64 with -march=haswell or later)
# hands the library fused code, and a replay or a committed hash changes with the user's flags.
# The flag is a usage requirement of umirope::umirope alone, never a global one; README.md
# ("Determinism in your build") says why to users.
target_compile_options(umirope PUBLIC $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)
target_link_libraries(umirope PRIVATE $<BUILD_INTERFACE:umirope_warnings>)
set_target_properties(umirope PROPERTIES EXPORT_NAME umirope)

# The other parts, in dependency order (apps and tests look for the libraries they use).
if(UMIROPE_BUILD_GAME)
  add_subdirectory(game)
endif()
if(UMIROPE_BUILD_TOOLS OR UMIROPE_BUILD_DEMO OR UMIROPE_BUILD_TESTS OR UMIROPE_BUILD_BENCH)
  add_subdirectory(toolkit)
endif()
if(UMIROPE_BUILD_TOOLS OR UMIROPE_BUILD_DEMO OR UMIROPE_BUILD_TESTS)
  add_subdirectory(render)
endif()
if(UMIROPE_BUILD_TOOLS OR UMIROPE_BUILD_DEMO)
  add_subdirectory(apps)
endif()
if(UMIROPE_BUILD_TESTS)
  # Without this ctest finds no tests and `make test` passes vacuously.
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/consumers)
endif()
if(UMIROPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation: the libraries with their headers, a CMake package (find_package(umirope)) and
# a pkg-config file. See README.md, "Use it in your game".
if(UMIROPE_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(UMIROPE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/umirope)
  set(UMIROPE_INSTALLED_TARGETS umirope)
  if(TARGET umirope_game)
    list(APPEND UMIROPE_INSTALLED_TARGETS umirope_game)
  endif()
  install(TARGETS ${UMIROPE_INSTALLED_TARGETS} EXPORT umiropeTargets FILE_SET HEADERS)
  install(EXPORT umiropeTargets NAMESPACE umirope:: DESTINATION ${UMIROPE_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/umiropeConfig.cmake.in ${PROJECT_BINARY_DIR}/umiropeConfig.cmake
    INSTALL_DESTINATION ${UMIROPE_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/umiropeConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/umiropeConfig.cmake ${PROJECT_BINARY_DIR}/umiropeConfigVersion.cmake
    DESTINATION ${UMIROPE_INSTALL_CMAKEDIR})

  # umirope.pc finds its prefix from where it is installed (${pcfiledir}), so that
  # `cmake --install build --prefix P` gives a pkg-config file that points into P.
  set(UMIROPE_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(IS_ABSOLUTE "${UMIROPE_PC_DIR}")
    set(UMIROPE_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH UMIROPE_PC_UP "/prefix/${UMIROPE_PC_DIR}" "/prefix")
    set(UMIROPE_PC_PREFIX "\${pcfiledir}/${UMIROPE_PC_UP}")
  endif()
  foreach(dir INCLUDEDIR LIBDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
      set(UMIROPE_PC_${dir} "${CMAKE_INSTALL_${dir}}")
    else()
      set(UMIROPE_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
    endif()
  endforeach()
  configure_file(umirope.pc.in ${PROJECT_BINARY_DIR}/umirope.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/umirope.pc DESTINATION ${UMIROPE_PC_DIR})
  install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  if(TARGET umirope_cli)
    install(TARGETS umirope_cli)
  endif()
endif()
