// Measured cost of one action on the Cortex-M4F, for the shapes
// tools/act-cost measures (the 9 ReLU shapes L {2,3,4} x U {32,64,128}):
// executed instructions per policy_act call under qemu-system-arm -icount,
// arm-none-eabi-gcc 12.2.1, -Os (the firmware's default) and -O3. The
// numbers are tools/act-cost's output, as in platform/cortex-m's table;
// tests/app/test_cost_plane.cpp checks this table against the one in
// platform/cortex-m/README.md.
// The multiply-accumulates (nasdqn::arch_macs) stay the compiler-independent
// figure; these are what one compiler makes of them on one core.
#pragma once

#include <string>

namespace nasdqn_app {

struct M4ActCost {
  double instructions_os = 0.0;
  double instructions_o3 = 0.0;
};

// false when the shape (an arch_name such as "3x64-relu") was not measured.
bool m4_act_cost_of(const std::string& shape, M4ActCost* out);

}  // namespace nasdqn_app
