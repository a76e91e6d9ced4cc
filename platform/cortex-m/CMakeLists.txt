# nasdqn on a Cortex-M4F: bare-metal firmware for the Arm MPS2 AN386 board
# as qemu-system-arm models it. A project of its own, configured with the
# Cortex-M4F toolchain file:
#
#   cmake -S platform/cortex-m -B build/cross/cortex-m4f \
#     -DCMAKE_TOOLCHAIN_FILE=$PWD/platform/toolchains/cortex-m4f.cmake
#   cmake --build build/cross/cortex-m4f -j$(nproc)
#   ctest --test-dir build/cross/cortex-m4f --output-on-failure
#
# Images (ELF, loaded by qemu with -kernel):
#   fw_mcu_golden       the MCU profile's golden run in the 128 KiB budget
#   fw_scenario_golden  the full golden scenario (storage in PSRAM)
#   fw_controller       the controller example: a policy in flash
#                       (example_policy.h, `nasdqn export --format header`)
#                       run for 10 episodes of `nasdqn evaluate --seed 1`
#   fw_hil              hardware in the loop: the firmware's own plant (a
#                       simulated rig) trained through nasdqn_trainer_act/tell
#   fw_act_cost         instructions per policy_act for the 9 ReLU shapes
#                       of `nasdqn bench --act` (act_cost.h; weights in
#                       PSRAM), counted under qemu -icount shift=0, with the
#                       Q-values' hashes (tests/golden/m4_act_cost.txt)
#   fw_reference        product-style: one agent training, UART output, no
#                       printf, no heap; the image of the size report
cmake_minimum_required(VERSION 3.21)
if(NOT CMAKE_BUILD_TYPE)
  # -Os: what a flash-constrained part is built with. The golden hashes do
  # not depend on it (every -O level must give the same bits).
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
endif()
project(nasdqn_cortex_m LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER MATCHES "arm-none-eabi")
  message(FATAL_ERROR "platform/cortex-m needs -DCMAKE_TOOLCHAIN_FILE=<src>/platform/toolchains/cortex-m4f.cmake")
endif()
get_filename_component(NASDQN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# Per-function stack usage (.su) and call graphs (.ci) next to each object,
# for the worst-case stack of the size report. Neither changes the code.
string(APPEND CMAKE_C_FLAGS " -fstack-usage -fcallgraph-info=su")
string(APPEND CMAKE_CXX_FLAGS " -fstack-usage -fcallgraph-info=su")

# The library exactly as a user project gets it (add_subdirectory), with its
# own private flags (-ffp-contract=off -fno-exceptions -fno-rtti).
set(NASDQN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(NASDQN_BUILD_APPS OFF CACHE BOOL "" FORCE)
add_subdirectory(${NASDQN_ROOT} nasdqn)
# Position-independent code buys nothing without a loader and costs a GOT
# indirection per global access; a bare-metal image links at fixed addresses.
set_target_properties(nasdqn PROPERTIES POSITION_INDEPENDENT_CODE OFF)

set(NASDQN_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
# The stack reserve below the top of the 128 KiB RAM budget
# (nasdqn::kMcuStackReserveBytes); the linker fails when .data + .bss leave
# less, and the tests compare the measured and the worst-case stack with it.
set(NASDQN_STACK_RESERVE 8192)
find_program(NASDQN_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)

add_library(fw_startup OBJECT startup.c)
target_compile_options(fw_startup PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${NASDQN_WERROR}>:-Werror>)
add_library(fw_port_semihosting OBJECT port_semihosting.cpp)
add_library(fw_port_uart OBJECT port_uart.cpp)
foreach(t fw_port_semihosting fw_port_uart)
  target_link_libraries(${t} PRIVATE nasdqn_warnings)
endforeach()

# nasdqn_firmware(NAME PORT semihosting|uart SOURCES ... [LINK_OPTIONS ...] [EXCLUDE_FROM_ALL])
function(nasdqn_firmware name)
  cmake_parse_arguments(ARG "EXCLUDE_FROM_ALL" "PORT" "SOURCES;LINK_OPTIONS" ${ARGN})
  set(exclude)
  if(ARG_EXCLUDE_FROM_ALL)
    set(exclude EXCLUDE_FROM_ALL)
  endif()
  add_executable(${name} ${exclude} ${ARG_SOURCES}
    $<TARGET_OBJECTS:fw_startup> $<TARGET_OBJECTS:fw_port_${ARG_PORT}>)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${NASDQN_LINKER_SCRIPT})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # libm for sqrtf: lib/ calls it only when vsqrt.f32 returns NaN (to set
  # errno). newlib-nano for memcpy/memset; no crt0: startup.c is the start.
  target_link_libraries(${name} PRIVATE nasdqn::nasdqn nasdqn_warnings m)
  target_link_options(${name} PRIVATE -T${NASDQN_LINKER_SCRIPT} -nostartfiles --specs=nano.specs
    -Wl,--defsym=_stack_reserve=${NASDQN_STACK_RESERVE}
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map ${ARG_LINK_OPTIONS})
endfunction()

# The heap must be unreachable: with these wraps, any reference to the
# allocator or to sbrk needs a __wrap_ symbol nobody defines.
set(NASDQN_NO_HEAP_LINK -Wl,--wrap=malloc,--wrap=_malloc_r,--wrap=_sbrk)

nasdqn_firmware(fw_mcu_golden PORT semihosting SOURCES fw_mcu_golden.cpp)
nasdqn_firmware(fw_scenario_golden PORT semihosting SOURCES fw_scenario_golden.cpp)
nasdqn_firmware(fw_controller PORT semihosting SOURCES fw_controller.cpp LINK_OPTIONS ${NASDQN_NO_HEAP_LINK})
# The act-cost image measures this tree's build type. Its -O3 figures come
# from a second tree configured with -DCMAKE_BUILD_TYPE=Release (tools/act-cost
# does both): that compiles the library, which add_subdirectory builds once
# per tree, at -O3 too, and it is the library's code that is measured. A
# second -O3 target in this tree would only recompile fw_act_cost.cpp.
nasdqn_firmware(fw_act_cost PORT semihosting SOURCES fw_act_cost.cpp LINK_OPTIONS ${NASDQN_NO_HEAP_LINK})
nasdqn_firmware(fw_reference PORT uart SOURCES fw_reference.cpp LINK_OPTIONS ${NASDQN_NO_HEAP_LINK})
# Hardware in the loop: the firmware's own plant, trained through the C API.
nasdqn_firmware(fw_hil PORT semihosting SOURCES fw_hil.cpp hil_loop.cpp hil_rig.cpp
  LINK_OPTIONS ${NASDQN_NO_HEAP_LINK})
# The same product link, built by a test (so the link itself is on record).
nasdqn_firmware(fw_reference_linkcheck EXCLUDE_FROM_ALL PORT uart SOURCES fw_reference.cpp
  LINK_OPTIONS ${NASDQN_NO_HEAP_LINK})

# --- tests ---------------------------------------------------------------
enable_testing()
# The firmware's hash equals the host's: MCU profile and full scenario.
add_test(NAME mcu_golden_firmware
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware.sh ${NASDQN_QEMU_SYSTEM_ARM}
          $<TARGET_FILE:fw_mcu_golden> ${NASDQN_ROOT}/tests/golden/mcu_golden.txt
          --stack ${NASDQN_STACK_RESERVE} ${CMAKE_BINARY_DIR} fw_mcu_golden)
add_test(NAME scenario_golden_firmware
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware.sh ${NASDQN_QEMU_SYSTEM_ARM}
          $<TARGET_FILE:fw_scenario_golden> ${NASDQN_ROOT}/tests/golden/golden_scenario.txt)
# The controller example's mean return over 10 evaluation episodes equals
# the host's (tests/test_example_policy.cpp checks the same stored bits).
add_test(NAME m4_controller_firmware
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware.sh ${NASDQN_QEMU_SYSTEM_ARM}
          $<TARGET_FILE:fw_controller> ${NASDQN_ROOT}/tests/golden/m4_controller.txt)
# The instructions of one policy_act per ReLU shape, counted under
# -icount shift=0: the Q-values' hashes equal the host's
# (tests/golden/m4_act_cost.txt, checked on the host by the act_cost suite)
# and the counts are plausible. The counts are those of this tree's build
# type; tools/act-cost measures a MinSizeRel and a Release tree.
add_test(NAME m4_act_cost_firmware
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_act_cost.sh ${NASDQN_QEMU_SYSTEM_ARM}
          $<TARGET_FILE:fw_act_cost> ${NASDQN_ROOT}/tests/golden/m4_act_cost.txt)
# The hardware-in-the-loop example's hash equals the host's run of the
# same loop through the C API (tests/test_hil.cpp).
add_test(NAME hil_firmware
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware.sh ${NASDQN_QEMU_SYSTEM_ARM}
          $<TARGET_FILE:fw_hil> ${NASDQN_ROOT}/tests/golden/hil_golden.txt)
set_tests_properties(mcu_golden_firmware scenario_golden_firmware m4_controller_firmware m4_act_cost_firmware
  hil_firmware PROPERTIES LABELS "cortex-m;golden" TIMEOUT 600)

# The archive built for the M4 references no allocator, exception runtime,
# guard or atexit.
add_test(NAME m4_archive_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_archive.sh ${CMAKE_NM} $<TARGET_FILE:nasdqn>)
# A product-style link with the heap wrapped away still succeeds.
add_test(NAME m4_no_heap_link
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fw_reference_linkcheck)
set_tests_properties(m4_archive_symbols m4_no_heap_link PROPERTIES LABELS "cortex-m;audit")

# Flash and RAM of the reference firmware against tests/golden/size.txt.
add_test(NAME m4_size
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/size_report.sh check ${NASDQN_ROOT}/tests/golden/size.txt
          ${CMAKE_SIZE} $<TARGET_FILE:fw_reference> ${CMAKE_BINARY_DIR} ${NASDQN_STACK_RESERVE})
set_tests_properties(m4_size PROPERTIES LABELS "cortex-m;size")

# The reference firmware boots and trains: its first episodes reach the UART.
add_test(NAME m4_reference_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reference.sh ${NASDQN_QEMU_SYSTEM_ARM} $<TARGET_FILE:fw_reference>)
set_tests_properties(m4_reference_smoke PROPERTIES LABELS "cortex-m" TIMEOUT 300)

# The flags audit over this build's compile commands (the M4's lib/ flags).
add_test(NAME flags_audit
  COMMAND ${NASDQN_ROOT}/tests/cross/audit_flags.sh ${CMAKE_BINARY_DIR}/compile_commands.json ${NASDQN_ROOT}/lib)
set_tests_properties(flags_audit PROPERTIES LABELS "cortex-m;audit")
