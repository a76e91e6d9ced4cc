// The pendulum's optimal expected return, by finite-horizon backward dynamic
// programming on the host in double precision: the ceiling a learner's
// returns are judged against, and the zero-torque and uniformly random
// policies as the floor.
//
//   V_T = 0,   V_t(s) = max_a [ r(s,a) + V_{t+1}(s') ]   (optimal)
//   mean = average of V_0 over the initial box, theta0 x omega0
//
// V_1..V_{T-1} live on a (theta, omega) grid and are read at successor
// states by bilinear interpolation; the first step is taken exactly from
// each quadrature point of the initial box, so a horizon-1 answer has no
// grid error at all. This is a model of the plant (libm, double), not the
// library's float plant: agreement is to the grid's accuracy, not bitwise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nasdqn/pendulum.h"

namespace nasdqn_app {

// The default grid resolves the optimal mean to ~0.1%: 1024 and 2048 nodes
// a side agree to 0.004% (balance, box 0.1), 0.08% (recover, 0.5) and 0.13%
// (swing-up, theta0 over the whole circle), and one solve takes ~2.5 s at
// -O3. Time and memory grow as nodes x horizon and nodes.
struct DpGrid {
  std::uint32_t theta_nodes = 1024;  // periodic over (-pi, pi], spacing 2 pi / n; 4..4096
  std::uint32_t omega_nodes = 1024;  // over [-max_speed, max_speed], both ends; 3..4096
  std::uint32_t quadrature = 128;    // midpoint points per axis of the initial box; 1..4096
};

// The three policies whose expected returns are computed side by side.
enum class DpPolicy : int { kOptimal = 0, kZeroTorque = 1, kRandom = 2 };
constexpr int kDpPolicyCount = 3;

struct DpState {
  double theta = 0.0;  // rad, in (-pi, pi]
  double omega = 0.0;  // rad/s, in [-max_speed, max_speed]
};

// One plant step in double, in the float plant's order of operations;
// returns the reward of the state before the step.
double dp_step(const nasdqn::PendulumConfig& config, DpState* state, int action);

// Checks the grid's sizes and the config (pendulum_validate); false with
// *error naming the problem.
bool dp_validate(const nasdqn::PendulumConfig& config, const DpGrid& grid, std::string* error);

// V_1 of the optimal and random policies on the grid (empty for horizon 1,
// where V_1 = V_T = 0, and always empty for zero torque).
struct DpSolution {
  nasdqn::PendulumConfig config;
  DpGrid grid;
  // [theta node * omega_nodes + omega node], with a ghost row theta_nodes
  // that repeats row 0 so interpolation never tests for the wrap.
  std::vector<double> v1[kDpPolicyCount];
};

// Runs the T-1 backward sweeps of the optimal and random policies together.
// Inputs must pass dp_validate. Memory: about 70 bytes per grid node (75 MB
// at the default grid).
DpSolution dp_solve(const nasdqn::PendulumConfig& config, const DpGrid& grid);

// V_0 at one state. Optimal and random: the exact first step, then V_1
// interpolated. Zero torque: an exact rollout of the whole horizon, not the
// grid. The unforced plant conserves energy (semi-implicit Euler is
// symplectic), so its value is nearly discontinuous along the separatrix and
// interpolation's numerical diffusion, which acts like friction, biases it
// badly (99 at 512 nodes a side, 120 at 2048, 134 exact, on `balance`).
double dp_value(const DpSolution& solution, DpPolicy policy, DpState state);

// The mean of V_0 over the initial box by the midpoint rule (one point on an
// axis whose range is 0).
double dp_mean_return(const DpSolution& solution, DpPolicy policy);

}  // namespace nasdqn_app
