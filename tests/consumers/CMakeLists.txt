# umirope used as a game uses it (README.md, "Use it in your game"): from an installed prefix with
# find_package, with pkg-config, as a subdirectory, through FetchContent, and built with every
# option OFF and no package to be found. Each test is a run of consume.cmake; the three CMake
# consumers build and run a ~30-line program (swing.cpp, add_subdirectory/mygame.cpp).
#
# Not under UMIROPE_SANITIZE: the installed library would carry ASan's symbols into consumers that
# do not link it, and the consumers rebuild the library unsanitized, which `make sanitize` would
# only pay for twice. `make test` runs them.
if(UMIROPE_SANITIZE)
  message(STATUS "tests/consumers: skipped under UMIROPE_SANITIZE")
  return()
endif()

set(work ${CMAKE_CURRENT_BINARY_DIR})
function(umirope_consumer_test name mode)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DMAIN_BUILD=${PROJECT_BINARY_DIR} -DWORK_DIR=${work} -DVERSION=${PROJECT_VERSION}
                   -DCXX=${CMAKE_CXX_COMPILER}
                   -DGENERATOR=${CMAKE_GENERATOR} -DWERROR=${UMIROPE_WERROR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ${ARGN})
endfunction()

# The install is a fixture: find_package and pkg-config both read the prefix it fills.
umirope_consumer_test(Consumer.InstallsPackageIntoPrefix install FIXTURES_SETUP umirope_prefix)
umirope_consumer_test(Consumer.FindPackageFromPrefixAsCxx17 find_package FIXTURES_REQUIRED umirope_prefix)
umirope_consumer_test(Consumer.PlayerOnARopeThroughFindPackage player FIXTURES_REQUIRED umirope_prefix)
umirope_consumer_test(Consumer.PkgConfigCflagsLibsAlone pkgconfig FIXTURES_REQUIRED umirope_prefix
                      SKIP_REGULAR_EXPRESSION "SKIP: ")
umirope_consumer_test(Consumer.AddSubdirectoryWithGame add_subdirectory)
umirope_consumer_test(Consumer.FetchContentFromLocalCheckout fetchcontent)
umirope_consumer_test(Consumer.EveryOptionOffNeedsNoPackage options_off)
umirope_consumer_test(Readme.ConsumerFilesAreTheReadmeSnippets readme)

# The command prints the version the package carries (project(VERSION), version.hpp).
string(REPLACE "." "\\." version_regex "${PROJECT_VERSION}")
add_test(NAME Version.CommandPrintsProjectVersion COMMAND umirope_cli --version)
set_tests_properties(Version.CommandPrintsProjectVersion PROPERTIES PASS_REGULAR_EXPRESSION "^umirope ${version_regex}\n$")
