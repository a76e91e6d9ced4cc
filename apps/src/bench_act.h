// `nasdqn bench --act`: the per-call cost of nasdqn::policy_act.
#pragma once

namespace nasdqn_app {

// Times policy_act for each of the 9 ReLU shapes (L in {2,3,4} x U in
// {32,64,128}) for `seconds` each and prints a markdown table (or JSON).
int bench_act(double seconds, bool json);

}  // namespace nasdqn_app
