# Bare-metal Arm Cortex-M4F (arm-none-eabi-gcc, newlib): Thumb-2, the
# single-precision FPv4-SP FPU (which has VFMA; lib/'s -ffp-contract=off
# keeps it unused) and the hard-float ABI. Used by platform/cortex-m:
#   cmake -S platform/cortex-m -B build/cross/cortex-m4f \
#     -DCMAKE_TOOLCHAIN_FILE=platform/toolchains/cortex-m4f.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No OS, no crt0 until the firmware brings its own: probe the compiler with
# static libraries instead of linked programs.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

find_program(CMAKE_NM arm-none-eabi-nm)
find_program(CMAKE_AR arm-none-eabi-ar)
find_program(CMAKE_RANLIB arm-none-eabi-ranlib)
find_program(CMAKE_OBJCOPY arm-none-eabi-objcopy)
find_program(CMAKE_SIZE arm-none-eabi-size)

set(NASDQN_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# Sections per function and object so that --gc-sections drops what the
# firmware does not call; no exceptions, RTTI or thread-safe statics (each
# pulls in runtime support a bare-metal image should not carry).
set(CMAKE_C_FLAGS_INIT "${NASDQN_MCU_FLAGS} -ffp-contract=off -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${NASDQN_MCU_FLAGS} -ffp-contract=off -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${NASDQN_MCU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
