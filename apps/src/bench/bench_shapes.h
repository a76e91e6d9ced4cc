// The network shapes both benchmarks time (`nasdqn bench`, `--act`): the
// paper's L in {2,3,4} x U in {32,64,128}, with one activation, in the order
// of the tables in apps/reference-run/README.md and platform/cortex-m/README.md.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/arch.h"

namespace nasdqn_app {

// All 9 shapes, or only the one named "LxU" (empty when `only` names none).
std::vector<nasdqn::ArchConfig> bench_shapes(nasdqn::Activation act, const std::string& only);

}  // namespace nasdqn_app
