// `nasdqn bench --act`: the per-call cost of nasdqn::policy_act.
#pragma once

#include <vector>

#include "nasdqn/arch.h"

namespace nasdqn_app {

// Times policy_act for each of `shapes` (bench_shapes.h) for `seconds`
// each and prints a markdown table (or JSON).
void bench_act(double seconds, bool json, const std::vector<nasdqn::ArchConfig>& shapes);

}  // namespace nasdqn_app
