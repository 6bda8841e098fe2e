# Uses umirope the way a game would, one way per MODE, and fails on the first thing that goes
# wrong. Run by ctest (tests/consumers/CMakeLists.txt):
#   cmake -DMODE=<mode> -DSOURCE_DIR=<checkout> -DMAIN_BUILD=<build> -DWORK_DIR=<dir> -DVERSION=<x.y.z>
#         -DCXX=<compiler> -DGENERATOR=<generator> [-DWERROR=ON] -P consume.cmake
# Modes:
#   install           cmake --install the main build into WORK_DIR/prefix and check what is there
#   find_package      find_package/ against that prefix (asks for C++17)
#   player            player/ against that prefix: a player on a driven end, platforms, tile
#                     edits, events and debug drawing, every check asserted (player.cpp)
#   pkgconfig         swing.cpp compiled with `pkg-config --cflags --libs umirope` alone
#   add_subdirectory  add_subdirectory/ with the checkout as third_party/umirope (links umirope::game)
#   fetchcontent      fetchcontent/ with FETCHCONTENT_SOURCE_DIR_UMIROPE = the checkout: nothing
#                     is downloaded (FETCHCONTENT_FULLY_DISCONNECTED)
#   options_off       the checkout alone with every UMIROPE_BUILD_* OFF and every package hidden
#   readme            every consumer file is in README.md word for word
# Each consumer directory holds only its CMakeLists.txt; the project is assembled in
# WORK_DIR/<mode>/src from it and the program it builds (swing.cpp, or mygame.cpp beside it).
cmake_minimum_required(VERSION 3.25)
set(HERE ${CMAKE_CURRENT_LIST_DIR})
set(PREFIX ${WORK_DIR}/prefix)
set(MAP ${SOURCE_DIR}/tests/data/cases/box_loop.txt)
set(JOBS 2) # the machines that run this have two cores
string(REPLACE "." "\\." VERSION_REGEX "${VERSION}")
set(SUBPROJECT_FLAGS -DUMIROPE_WERROR=${WERROR})

# Runs a command; stops with its output when it fails. OUT receives stdout.
function(run out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${stdout}\n${stderr}")
  endif()
  set(${out} "${stdout}" PARENT_SCOPE)
endfunction()

# A fresh source tree for a consumer: its CMakeLists.txt and its program.
function(assemble consumer program)
  set(src ${WORK_DIR}/${MODE}/src)
  file(REMOVE_RECURSE ${WORK_DIR}/${MODE})
  file(MAKE_DIRECTORY ${src})
  if(EXISTS ${HERE}/${consumer}/${program})
    set(program ${HERE}/${consumer}/${program})
  else()
    set(program ${HERE}/${program})
  endif()
  file(COPY ${HERE}/${consumer}/CMakeLists.txt ${program} DESTINATION ${src})
endfunction()

# Configures and builds WORK_DIR/<mode>/src into WORK_DIR/<mode>/build.
function(configure_and_build)
  set(src ${WORK_DIR}/${MODE}/src)
  set(bin ${WORK_DIR}/${MODE}/build)
  run(out ${CMAKE_COMMAND} -S ${src} -B ${bin} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
      -DCMAKE_EXPORT_COMPILE_COMMANDS=ON ${ARGN})
  message(STATUS "configured ${MODE}:\n${out}")
  run(out ${CMAKE_COMMAND} --build ${bin} -j ${JOBS})
endfunction()

# Runs a built program on the README's map and checks that the rope wrapped the box's corner.
function(check_swing exe)
  run(out ${exe} ${MAP})
  message(STATUS "${exe}:\n${out}")
  if(NOT out MATCHES "umirope ${VERSION_REGEX}, bends: [1-9]" OR NOT out MATCHES "bend \\(72, 32\\)")
    message(FATAL_ERROR "expected 'umirope ${VERSION}, bends: N' and 'bend (72, 32)' from ${exe}, got:\n${out}")
  endif()
endfunction()

# The compile command of a source file, from compile_commands.json.
function(compile_command out file)
  file(READ ${WORK_DIR}/${MODE}/build/compile_commands.json json)
  string(JSON n LENGTH "${json}")
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON f GET "${json}" ${i} file)
    if(f MATCHES "/${file}$")
      string(JSON command GET "${json}" ${i} command)
      set(${out} "${command}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "${file} is not in compile_commands.json")
endfunction()

# -ffp-contract=off reaches the code that includes umirope's headers, as a usage requirement of
# umirope::umirope (README, "Determinism in your build").
function(check_fp_contract file)
  compile_command(command ${file})
  if(NOT command MATCHES "-ffp-contract=off")
    message(FATAL_ERROR "${file} is compiled without -ffp-contract=off:\n${command}")
  endif()
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE ${PREFIX})
  run(out ${CMAKE_COMMAND} --install ${MAIN_BUILD} --prefix ${PREFIX})
  include(GNUInstallDirs)
  foreach(file include/umirope/umirope.hpp include/umirope/version.hpp include/umirope_game/game.hpp
               ${CMAKE_INSTALL_LIBDIR}/libumirope.a ${CMAKE_INSTALL_LIBDIR}/libumirope_game.a
               ${CMAKE_INSTALL_LIBDIR}/cmake/umirope/umiropeConfig.cmake
               ${CMAKE_INSTALL_LIBDIR}/cmake/umirope/umiropeConfigVersion.cmake
               ${CMAKE_INSTALL_LIBDIR}/cmake/umirope/umiropeTargets.cmake
               ${CMAKE_INSTALL_LIBDIR}/pkgconfig/umirope.pc share/doc/umirope/LICENSE bin/umirope)
    if(NOT EXISTS ${PREFIX}/${file})
      message(FATAL_ERROR "cmake --install put no ${file} into ${PREFIX}")
    endif()
  endforeach()
  # The build-only parts (our warning flags, the JSON reader of the game) stay out of the package.
  file(READ ${PREFIX}/${CMAKE_INSTALL_LIBDIR}/cmake/umirope/umiropeTargets.cmake targets)
  if(targets MATCHES "umirope_warnings|nlohmann")
    message(FATAL_ERROR "umiropeTargets.cmake names umirope_warnings or nlohmann:\n${targets}")
  endif()

elseif(MODE STREQUAL "find_package")
  assemble(find_package swing.cpp)
  configure_and_build(-DCMAKE_PREFIX_PATH=${PREFIX})
  # The consumer asked for C++17: umirope::umirope's cxx_std_20 raised it.
  compile_command(command swing.cpp)
  if(NOT command MATCHES "-std=(c|gnu)\\+\\+(20|2a)")
    message(FATAL_ERROR "swing.cpp is not compiled as C++20:\n${command}")
  endif()
  check_fp_contract(swing.cpp)
  check_swing(${WORK_DIR}/${MODE}/build/swing)

elseif(MODE STREQUAL "player")
  assemble(player player.cpp)
  configure_and_build(-DCMAKE_PREFIX_PATH=${PREFIX})
  check_fp_contract(player.cpp)
  run(out ${WORK_DIR}/${MODE}/build/player) # exits 1, naming each check that failed
  message(STATUS "player:\n${out}")
  if(NOT out MATCHES "player: all [0-9]+ checks passed")
    message(FATAL_ERROR "expected 'player: all N checks passed', got:\n${out}")
  endif()

elseif(MODE STREQUAL "pkgconfig")
  find_program(PKG_CONFIG NAMES pkg-config pkgconf)
  if(NOT PKG_CONFIG)
    message("SKIP: no pkg-config (Debian: pkgconf)")
    return() # reported as skipped through SKIP_REGULAR_EXPRESSION
  endif()
  set(dir ${WORK_DIR}/${MODE})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  include(GNUInstallDirs)
  set(env PKG_CONFIG_PATH=${PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  run(version ${CMAKE_COMMAND} -E env ${env} ${PKG_CONFIG} --modversion umirope)
  if(NOT version MATCHES "^${VERSION_REGEX}\n")
    message(FATAL_ERROR "pkg-config --modversion umirope printed '${version}'")
  endif()
  # As the README has it, and nothing else on the command line.
  run(out ${CMAKE_COMMAND} -E env ${env} sh -c
      "'${CXX}' '${HERE}/swing.cpp' -o '${dir}/swing' $(${PKG_CONFIG} --cflags --libs umirope)")
  check_swing(${dir}/swing)

elseif(MODE STREQUAL "add_subdirectory")
  assemble(add_subdirectory mygame.cpp)
  file(MAKE_DIRECTORY ${WORK_DIR}/${MODE}/src/third_party)
  file(CREATE_LINK ${SOURCE_DIR} ${WORK_DIR}/${MODE}/src/third_party/umirope SYMBOLIC)
  configure_and_build(-DCMAKE_PROJECT_mygame_INCLUDE=${HERE}/etiquette.cmake -DUMIROPE_EXPECT_GAME=ON
                      ${SUBPROJECT_FLAGS})
  foreach(dir bin lib)
    if(EXISTS ${WORK_DIR}/${MODE}/build/${dir})
      message(FATAL_ERROR "umirope made ${dir}/ in the consumer's build directory")
    endif()
  endforeach()
  check_fp_contract(mygame.cpp)
  run(out ${WORK_DIR}/${MODE}/build/mygame)
  message(STATUS "mygame:\n${out}")
  if(NOT out MATCHES "hooked at" OR NOT out MATCHES "bend \\(56, 40\\)")
    message(FATAL_ERROR "expected the lure to hook and the line to bend at the ledge's corner (56, 40), got:\n${out}")
  endif()

elseif(MODE STREQUAL "fetchcontent")
  assemble(fetchcontent swing.cpp)
  configure_and_build(-DFETCHCONTENT_SOURCE_DIR_UMIROPE=${SOURCE_DIR} -DFETCHCONTENT_FULLY_DISCONNECTED=ON
                      -DCMAKE_PROJECT_swing_INCLUDE=${HERE}/etiquette.cmake -DUMIROPE_EXPECT_GAME=OFF
                      ${SUBPROJECT_FLAGS})
  check_fp_contract(swing.cpp)
  check_swing(${WORK_DIR}/${MODE}/build/swing)

elseif(MODE STREQUAL "options_off")
  # Every package the full build uses is hidden twice over: find_package of each name fails
  # (CMAKE_DISABLE_FIND_PACKAGE_*, an error if it is REQUIRED), and every find_* command
  # searches an empty root only (stb is found with find_library and find_path).
  set(bin ${WORK_DIR}/${MODE}/build)
  set(empty ${WORK_DIR}/${MODE}/empty-root)
  file(REMOVE_RECURSE ${WORK_DIR}/${MODE})
  file(MAKE_DIRECTORY ${empty})
  set(hide "")
  foreach(pkg SDL2 box2d GTest benchmark CLI11 nlohmann_json Threads)
    list(APPEND hide -DCMAKE_DISABLE_FIND_PACKAGE_${pkg}=ON)
  endforeach()
  run(out ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${bin} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
      -DUMIROPE_BUILD_TESTS=OFF -DUMIROPE_BUILD_BENCH=OFF -DUMIROPE_BUILD_DEMO=OFF
      -DUMIROPE_BUILD_TOOLS=OFF -DUMIROPE_BUILD_GAME=OFF -DUMIROPE_WERROR=${WERROR} ${hide}
      -DCMAKE_FIND_ROOT_PATH=${empty} -DCMAKE_FIND_ROOT_PATH_MODE_PACKAGE=ONLY
      -DCMAKE_FIND_ROOT_PATH_MODE_LIBRARY=ONLY -DCMAKE_FIND_ROOT_PATH_MODE_INCLUDE=ONLY
      -DCMAKE_FIND_ROOT_PATH_MODE_PROGRAM=NEVER)
  message(STATUS "configured with every option OFF:\n${out}")
  # Whatever a find_* command or find_package found or missed is cached as a PATH or FILEPATH.
  file(STRINGS ${bin}/CMakeCache.txt found REGEX "^[A-Za-z0-9_.+-]+:(PATH|FILEPATH)=")
  list(FILTER found EXCLUDE REGEX "^CMAKE_")
  if(found)
    message(FATAL_ERROR "with every option OFF the build still looked for: ${found}")
  endif()
  run(out ${CMAKE_COMMAND} --build ${bin} -j ${JOBS})
  run(out ${CMAKE_COMMAND} --install ${bin} --prefix ${WORK_DIR}/${MODE}/prefix)
  # That prefix has the rope alone: a game asking for umirope::game is told why it is missing.
  set(ask ${WORK_DIR}/${MODE}/asks-for-game)
  file(MAKE_DIRECTORY ${ask})
  file(WRITE ${ask}/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)\nproject(asks LANGUAGES CXX)\n"
                                   "find_package(umirope 0.2 REQUIRED COMPONENTS game)\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${ask} -B ${ask}/build -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/${MODE}/prefix
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(rc EQUAL 0 OR NOT stderr MATCHES "installed without umirope::game")
    message(FATAL_ERROR "COMPONENTS game on a core-only install: exit ${rc}, no reason given:\n${stdout}\n${stderr}")
  endif()

elseif(MODE STREQUAL "readme")
  file(READ ${SOURCE_DIR}/README.md readme)
  foreach(file swing.cpp find_package/CMakeLists.txt add_subdirectory/CMakeLists.txt fetchcontent/CMakeLists.txt)
    file(READ ${HERE}/${file} text)
    string(FIND "${readme}" "${text}```" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "README.md has no code block that is exactly tests/consumers/${file}:\n${text}")
    endif()
  endforeach()

else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
