#include "report/m4_act_cost.h"

namespace nasdqn_app {
namespace {

struct Row {
  const char* shape;
  double os;
  double o3;
};

// tools/act-cost on the firmware toolchain of platform/toolchains/cortex-m4f.cmake.
constexpr Row kMeasured[] = {
    {"2x32-relu", 22354, 11993},   {"2x64-relu", 77072, 37913},   {"2x128-relu", 284818, 132761},
    {"3x32-relu", 40108, 20802},   {"3x64-relu", 145229, 69762},  {"3x128-relu", 552077, 253698},
    {"4x32-relu", 57875, 29609},   {"4x64-relu", 213399, 101609}, {"4x128-relu", 819351, 374633},
};

}  // namespace

bool m4_act_cost_of(const std::string& shape, M4ActCost* out) {
  for (const Row& r : kMeasured) {
    if (shape == r.shape) {
      out->instructions_os = r.os;
      out->instructions_o3 = r.o3;
      return true;
    }
  }
  return false;
}

}  // namespace nasdqn_app
