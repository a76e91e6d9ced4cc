# 32-bit ARM Linux (armhf) with -mfpu=neon-vfpv4: VFPv4 has the fused
# multiply-add instruction VFMA, and NEON a SIMD unit whose float arithmetic
# flushes subnormals to zero. Results must still equal every other target's:
# lib/ is built with -ffp-contract=off (no fusing) and gcc/clang do not
# vectorise float code onto NEON without a fast-math flag.
set(NASDQN_TRIPLE arm-linux-gnueabihf)
set(NASDQN_PROCESSOR arm)
set(NASDQN_QEMU qemu-arm)
set(NASDQN_TARGET_FLAGS "-mfpu=neon-vfpv4")
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
