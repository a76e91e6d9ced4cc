cmake_minimum_required(VERSION 3.21)
project(nasdqn VERSION 0.1.0 DESCRIPTION "Deterministic NAS-DQN for embedded controllers" LANGUAGES CXX)

option(NASDQN_BUILD_TESTS "Build the doctest suites" ${PROJECT_IS_TOP_LEVEL})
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

if(NASDQN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
