// `nasdqn bench --act`: the per-call cost of nasdqn::policy_act.
#pragma once

#include <string>

#include "nasdqn/arch.h"

namespace nasdqn_app {

// Times policy_act for each of the 9 shapes (L in {2,3,4} x U in
// {32,64,128}) with activation `act` (only `only`, "LxU", if not empty) for
// `seconds` each and prints a markdown table (or JSON).
int bench_act(double seconds, bool json, nasdqn::Activation act, const std::string& only);

}  // namespace nasdqn_app
