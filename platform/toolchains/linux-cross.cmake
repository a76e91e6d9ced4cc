# Shared body of the Linux cross toolchain files (aarch64, armhf). The
# including file sets NASDQN_TRIPLE, NASDQN_PROCESSOR, NASDQN_QEMU and
# optionally NASDQN_TARGET_FLAGS, then includes this file.
#
#   -DNASDQN_CROSS_CLANG=ON   use clang++ --target=<triple> with the gcc
#                             cross sysroot instead of <triple>-g++
#
# Test binaries run under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR), which
# finds the target's dynamic loader and libraries through -L /usr/<triple>.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${NASDQN_PROCESSOR})

# Toolchain files are re-read inside try_compile projects; forward the knob.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES NASDQN_CROSS_CLANG)

set(NASDQN_SYSROOT /usr/${NASDQN_TRIPLE})
if(NASDQN_CROSS_CLANG)
  set(CMAKE_C_COMPILER clang)
  set(CMAKE_CXX_COMPILER clang++)
  set(CMAKE_C_COMPILER_TARGET ${NASDQN_TRIPLE})
  set(CMAKE_CXX_COMPILER_TARGET ${NASDQN_TRIPLE})
else()
  set(CMAKE_C_COMPILER ${NASDQN_TRIPLE}-gcc)
  set(CMAKE_CXX_COMPILER ${NASDQN_TRIPLE}-g++)
endif()
# Binutils of the target (CMake would otherwise pick the host's nm/ar for
# clang): the symbols test inspects the archive with CMAKE_NM.
find_program(NASDQN_CROSS_NM ${NASDQN_TRIPLE}-nm)
find_program(NASDQN_CROSS_AR ${NASDQN_TRIPLE}-ar)
find_program(NASDQN_CROSS_RANLIB ${NASDQN_TRIPLE}-ranlib)
if(NASDQN_CROSS_NM)
  set(CMAKE_NM ${NASDQN_CROSS_NM} CACHE FILEPATH "nm of the target")
endif()
if(NASDQN_CROSS_AR)
  set(CMAKE_AR ${NASDQN_CROSS_AR} CACHE FILEPATH "ar of the target")
  set(CMAKE_RANLIB ${NASDQN_CROSS_RANLIB} CACHE FILEPATH "ranlib of the target")
endif()

if(NASDQN_TARGET_FLAGS)
  set(CMAKE_C_FLAGS_INIT "${NASDQN_TARGET_FLAGS}")
  set(CMAKE_CXX_FLAGS_INIT "${NASDQN_TARGET_FLAGS}")
endif()

set(CMAKE_FIND_ROOT_PATH ${NASDQN_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# doctest is header-only and lives in the host's /usr/include, which must
# not reach a cross compiler's include path (the host's glibc headers would
# shadow the sysroot's). This package config exposes doctest/doctest.h alone.
set(doctest_DIR ${CMAKE_CURRENT_LIST_DIR}/doctest CACHE PATH "doctest for cross builds")

set(CMAKE_CROSSCOMPILING_EMULATOR ${NASDQN_QEMU} -L ${NASDQN_SYSROOT})
