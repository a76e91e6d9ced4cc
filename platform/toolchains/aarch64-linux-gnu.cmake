# 64-bit ARM Linux (Debian arm64) with g++-aarch64-linux-gnu; tests run
# under qemu-aarch64. Usage:
#   cmake -S . -B build/cross/aarch64 \
#     -DCMAKE_TOOLCHAIN_FILE=platform/toolchains/aarch64-linux-gnu.cmake
set(NASDQN_TRIPLE aarch64-linux-gnu)
set(NASDQN_PROCESSOR aarch64)
set(NASDQN_QEMU qemu-aarch64)
# AArch64 always has fused multiply-add; -ffp-contract=off in lib/ keeps it
# from being used.
set(NASDQN_TARGET_FLAGS "")
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
