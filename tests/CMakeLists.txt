# doctest::doctest comes from the top level's find_package (NASDQN_BUILD_TESTS).

# Test code compares against double-precision references on purpose, so the
# suites drop -Wconversion/-Wdouble-promotion; lib/ and apps/ keep them.
add_library(nasdqn_test_warnings INTERFACE)
target_compile_options(nasdqn_test_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${NASDQN_WERROR}>:-Werror>)

# doctest's main() compiled once and shared by every suite.
add_library(nasdqn_test_main OBJECT doctest_main.cpp)
target_link_libraries(nasdqn_test_main PUBLIC doctest::doctest)
target_compile_features(nasdqn_test_main PUBLIC cxx_std_17)

set(NASDQN_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden)

# nasdqn_add_suite(NAME [LABELS l1 l2 ...] [SOURCES extra.cpp ...])
# Suites are compiled with -ffp-contract=off too: tests recompute library
# arithmetic in the same order and compare bits.
function(nasdqn_add_suite name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES" ${ARGN})
  add_executable(test_${name} test_${name}.cpp ${ARG_SOURCES} $<TARGET_OBJECTS:nasdqn_test_main>)
  target_link_libraries(test_${name} PRIVATE nasdqn::nasdqn doctest::doctest nasdqn_test_warnings)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(test_${name} PRIVATE -ffp-contract=off)
  target_compile_definitions(test_${name} PRIVATE NASDQN_GOLDEN_DIR="${NASDQN_GOLDEN_DIR}")
  add_test(NAME ${name} COMMAND test_${name})
  set(labels unit ${ARG_LABELS})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

nasdqn_add_suite(dmath)
nasdqn_add_suite(rng)
nasdqn_add_suite(pendulum)
nasdqn_add_suite(plant)
nasdqn_add_suite(cartpole)
nasdqn_add_suite(mountain_car)
nasdqn_add_suite(acrobot)
nasdqn_add_suite(mlp)
nasdqn_add_suite(kernels)
nasdqn_add_suite(replay)
nasdqn_add_suite(dqn)
nasdqn_add_suite(trainer)
nasdqn_add_suite(act_tell)
nasdqn_add_suite(external_plant)
nasdqn_add_suite(controller)
nasdqn_add_suite(transfer)
nasdqn_add_suite(transfer_modes)
nasdqn_add_suite(grow)
nasdqn_add_suite(race)
nasdqn_add_suite(names)
nasdqn_add_suite(config_fields)
nasdqn_add_suite(agent_presets)
nasdqn_add_suite(agent_table)
nasdqn_add_suite(algorithm1)
nasdqn_add_suite(checkpoint)
# Outside Release builds (-O0, the sanitizers, the emulated cross targets)
# the checkpoint suite's resume and bit-flip sweeps run in their light form
# (test_checkpoint.cpp says what it keeps); the Release build runs them whole.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  set_tests_properties(checkpoint PROPERTIES ENVIRONMENT "NASDQN_CHECKPOINT_SWEEP=light")
  # Likewise act_tell's equality with trainer_step: nas, grow and race
  # outside Release, every agent in it.
  set_tests_properties(act_tell PROPERTIES ENVIRONMENT "NASDQN_ACT_TELL_SWEEP=light")
endif()
nasdqn_add_suite(policy)
nasdqn_add_suite(observation_check)
nasdqn_add_suite(example_policy)
nasdqn_add_suite(act_cost LABELS golden)
nasdqn_add_suite(golden LABELS golden SOURCES support/golden_text.cpp)
nasdqn_add_suite(mcu_profile LABELS golden SOURCES support/golden_text.cpp)
# The hardware-in-the-loop example's loop and rig (platform/cortex-m), run
# on the host; fw_hil runs the same sources on the Cortex-M4F.
set(NASDQN_HIL_SOURCES ${PROJECT_SOURCE_DIR}/platform/cortex-m/hil_loop.cpp
                       ${PROJECT_SOURCE_DIR}/platform/cortex-m/hil_rig.cpp)
nasdqn_add_suite(hil LABELS golden SOURCES ${NASDQN_HIL_SOURCES})
target_include_directories(test_hil PRIVATE ${PROJECT_SOURCE_DIR}/platform/cortex-m)
add_executable(golden_print golden_print.cpp support/golden_text.cpp ${NASDQN_HIL_SOURCES})
target_link_libraries(golden_print PRIVATE nasdqn::nasdqn)
target_include_directories(golden_print PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/platform/cortex-m)
target_compile_options(golden_print PRIVATE -ffp-contract=off)
nasdqn_add_suite(learning LABELS slow)
# distill_pairs runs as four ctest entries, each distilling from a quarter
# of the teachers (NASDQN_DISTILL_SHARD=k/4: teachers s with s % 4 == k).
# The default run keeps quarter 0: 7 teachers that between them have every
# depth, width and activation of the space, each to all 27 students (189 of
# the 729 pairs); the other three quarters are label "long"
# (tools/test --full runs all 729). All of them take 4-8 min of CPU on a
# 2-core AMD EPYC (AVX2).
nasdqn_add_suite(distill_pairs LABELS slow)
set_tests_properties(distill_pairs PROPERTIES TIMEOUT 1200 ENVIRONMENT "NASDQN_DISTILL_SHARD=0/4")
foreach(quarter 1 2 3)
  add_test(NAME distill_pairs_${quarter} COMMAND test_distill_pairs)
  set_tests_properties(distill_pairs_${quarter} PROPERTIES TIMEOUT 1200 LABELS "unit;slow;long"
                       ENVIRONMENT "NASDQN_DISTILL_SHARD=${quarter}/4")
endforeach()
set_tests_properties(learning PROPERTIES TIMEOUT 1200)

# No allocation after init: global operator new/delete replaced and the C
# allocator wrapped at link time, counting every call once armed.
nasdqn_add_suite(no_alloc)
target_link_options(test_no_alloc PRIVATE
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free)

# lib/ links to nothing that allocates, throws or calls libm transcendentals.
add_test(NAME symbols COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh $<TARGET_FILE:nasdqn> ${CMAKE_NM})
set_tests_properties(symbols PROPERTIES LABELS "unit;audit")

# find_package(nasdqn) and add_subdirectory() both work for a user project.
add_test(NAME consumer_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_package PROPERTIES LABELS "unit;package")

if(TARGET nasdqn_app_core)
  add_subdirectory(app)
endif()

# The C interface, compiled as C99.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/c_api/CMakeLists.txt)
  add_subdirectory(c_api)
endif()

# Cross-target and flag-audit checks.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cross/CMakeLists.txt)
  add_subdirectory(cross)
endif()

# The checkpoint loader's fuzz regressions; tools/fuzz fuzzes.
add_subdirectory(fuzz)

# The documentation's links resolve and its measured figures equal the files
# and tools that measure them (tools/check-docs says how they are marked).
if(TARGET nasdqn_cli)
  add_test(NAME docs_check
    COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check-docs --nasdqn $<TARGET_FILE:nasdqn_cli>)
  set_tests_properties(docs_check PROPERTIES LABELS "unit")
endif()
