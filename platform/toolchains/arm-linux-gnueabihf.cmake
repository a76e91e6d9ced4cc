# 32-bit ARM Linux (Debian armhf: ARMv7-A, Thumb-2, VFPv3-D16, hard-float
# ABI) with the compiler's default FPU; tests run under qemu-arm.
set(NASDQN_TRIPLE arm-linux-gnueabihf)
set(NASDQN_PROCESSOR arm)
set(NASDQN_QEMU qemu-arm)
set(NASDQN_TARGET_FLAGS "")
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
