cmake_minimum_required(VERSION 3.21)
project(nasdqn VERSION 0.1.0 DESCRIPTION "Deterministic NAS-DQN for embedded controllers" LANGUAGES CXX)

# The doctest suites. AUTO, the default at top level, builds them when
# doctest is found and otherwise says so in one line, so that the library
# and the app build on a machine without it. ON requires doctest: a build
# meant to test (CMakePresets.json, so tools/test; tools/crosscheck,
# tools/regen-golden) must fail at configure rather than pass by testing
# nothing. OFF skips them, and is the default as a subproject.
if(PROJECT_IS_TOP_LEVEL)
  set(nasdqn_tests_default AUTO)
else()
  set(nasdqn_tests_default OFF)
endif()
set(NASDQN_BUILD_TESTS ${nasdqn_tests_default} CACHE STRING
    "Build the doctest suites: AUTO (when doctest is found), ON (doctest required) or OFF")
set_property(CACHE NASDQN_BUILD_TESTS PROPERTY STRINGS AUTO ON OFF)
option(NASDQN_BUILD_APPS "Build the host app" ${PROJECT_IS_TOP_LEVEL})
option(NASDQN_NATIVE "Compile for the build machine's CPU (-march=native); results do not change" OFF)
option(NASDQN_WERROR "Treat warnings as errors" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Flags every nasdqn target gets. -ffp-contract=off forbids fused
# multiply-add contraction (clang contracts by default; gcc does with
# -march that has FMA): a fused a*b+c rounds once instead of twice and would
# make results depend on the CPU. No fast-math family flag may appear.
add_library(nasdqn_warnings INTERFACE)
target_compile_options(nasdqn_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion
  $<$<BOOL:${NASDQN_WERROR}>:-Werror>)
if(NASDQN_NATIVE)
  add_compile_options(-march=native)
endif()

add_subdirectory(lib)

if(NASDQN_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(platform/host)
  add_subdirectory(apps)
endif()

string(TOUPPER "${NASDQN_BUILD_TESTS}" nasdqn_tests_mode)
if(nasdqn_tests_mode STREQUAL "AUTO")
  find_package(doctest QUIET)
  if(doctest_FOUND)
    set(nasdqn_tests ON)
  else()
    set(nasdqn_tests OFF)
    message(STATUS "nasdqn: doctest not found, the test suites are skipped "
                   "(install doctest-dev, or run tools/test, which installs it)")
  endif()
elseif(NASDQN_BUILD_TESTS)
  find_package(doctest REQUIRED)
  set(nasdqn_tests ON)
else()
  set(nasdqn_tests OFF)
endif()
if(nasdqn_tests)
  enable_testing()
  add_subdirectory(tests)
endif()
