# Suites for the host app's code (apps/src via nasdqn_app_core). Each
# tests/app/test_*.cpp is one suite; the fixtures under tests/app/data are
# reachable through NASDQN_APP_TEST_DATA.
file(GLOB NASDQN_APP_SUITES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${NASDQN_APP_SUITES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(app_${name} ${src} $<TARGET_OBJECTS:nasdqn_test_main>)
  target_link_libraries(app_${name} PRIVATE nasdqn_app_core doctest::doctest nasdqn_test_warnings)
  target_compile_definitions(app_${name} PRIVATE
    NASDQN_APP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NASDQN_APP_BINARY="$<TARGET_FILE:nasdqn_cli>"
    NASDQN_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    NASDQN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(app_${name} nasdqn_cli)
  add_test(NAME app_${name} COMMAND app_${name})
  set_tests_properties(app_${name} PROPERTIES LABELS "unit;app")
endforeach()
# apps/src's folders include only downwards (apps/CMakeLists.txt gives the
# order): one line per include that points the wrong way.
add_test(NAME app_layers COMMAND ${PROJECT_SOURCE_DIR}/tools/lib/check-app-layers)
set_tests_properties(app_layers PROPERTIES LABELS "unit")

# 2000 episodes: seconds at -O3, minutes under -O0 or sanitizers.
if(TARGET app_test_memory)
  set_tests_properties(app_test_memory PROPERTIES LABELS "app;slow")
endif()
# 2 x 20,000 episodes: minutes at -O3; only tools/test --full runs it.
if(TARGET app_test_soak)
  set_tests_properties(app_test_soak PROPERTIES LABELS "app;long" TIMEOUT 3600)
endif()
if(TARGET app_test_reference_study)
  set_tests_properties(app_test_reference_study PROPERTIES LABELS "app;slow")
endif()

# The I/O-fault suite fails each file call of its runs in turn: every call
# in optimised builds, every 5th (a different fifth per test case) under
# -O0 and the sanitizers, where each of the thousand processes is slow.
if(TARGET app_test_io_faults)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    set_tests_properties(app_test_io_faults PROPERTIES ENVIRONMENT "NASDQN_FAULT_SWEEP_STRIDE=1")
  else()
    set_tests_properties(app_test_io_faults PROPERTIES ENVIRONMENT "NASDQN_FAULT_SWEEP_STRIDE=5")
  endif()
endif()

# The crash suite's long form kills at every file call of its runs instead
# of a spread of them (test_crash_resume.cpp); optional: label "long".
# Under -O0 and the sanitizers the default form kills at a quarter of the
# spread (the named cases kept): on a 2-core AMD EPYC (AVX2) the full
# spread took 17 min of a clang -O0 build, the light one 3 min (tools/test
# runs it in the ASan build; clang -O0 runs it with --full).
if(TARGET app_test_crash_resume)
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
    set_tests_properties(app_test_crash_resume PROPERTIES ENVIRONMENT "NASDQN_CRASH_SWEEP=light")
  endif()
  add_test(NAME app_test_crash_resume_long COMMAND app_test_crash_resume)
  set_tests_properties(app_test_crash_resume_long PROPERTIES LABELS "app;long" ENVIRONMENT "NASDQN_CRASH_SWEEP=all")
endif()

# The plant on the other end of `nasdqn train --plant stdio` in
# test_plant_pipe: CartPole stepped in its own process.
add_executable(nasdqn_cartpole_pipe_plant pipe_plant/cartpole_pipe_plant.cpp)
target_link_libraries(nasdqn_cartpole_pipe_plant PRIVATE nasdqn nasdqn_test_warnings)
if(TARGET app_test_plant_pipe)
  target_compile_definitions(app_test_plant_pipe PRIVATE NASDQN_PIPE_PLANT="$<TARGET_FILE:nasdqn_cartpole_pipe_plant>")
  add_dependencies(app_test_plant_pipe nasdqn_cartpole_pipe_plant)
endif()

# test_export compiles the C++ header `nasdqn export --format header`
# generates, at test time, with this build's compiler and flags, links it
# with this build's libnasdqn.a, and runs the controller example.
if(TARGET app_test_export)
  target_compile_definitions(app_test_export PRIVATE
    NASDQN_CXX="${CMAKE_CXX_COMPILER}"
    NASDQN_CXX_FLAGS="${CMAKE_CXX_FLAGS}"
    NASDQN_LD_FLAGS="${CMAKE_EXE_LINKER_FLAGS}"
    NASDQN_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/lib/include"
    NASDQN_LIBRARY="$<TARGET_FILE:nasdqn>"
    NASDQN_CONTROLLER_EXAMPLE="$<TARGET_FILE:nasdqn_controller_example>")
  add_dependencies(app_test_export nasdqn_controller_example)
endif()
