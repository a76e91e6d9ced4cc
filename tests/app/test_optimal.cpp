// `nasdqn optimal`'s dynamic programming against answers computed another
// way: closed form at horizon 1, all 9 action sequences at horizon 2, grid
// refinement beyond, and the command line's bad-input convention.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cli_harness.h"
#include "optimal/optimal_return.h"

using namespace nasdqn_app;

namespace {

DpGrid grid_of(std::uint32_t theta_nodes, std::uint32_t omega_nodes, std::uint32_t quadrature = 64) {
  DpGrid g;
  g.theta_nodes = theta_nodes;
  g.omega_nodes = omega_nodes;
  g.quadrature = quadrature;
  return g;
}

double mean_on(const nasdqn::PendulumConfig& c, const DpGrid& g, DpPolicy policy) {
  return dp_mean_return(dp_solve(c, g), policy);
}

// The return of one action sequence, stepped exactly in double.
double sequence_return(const nasdqn::PendulumConfig& c, DpState s, const int* actions, int n) {
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += dp_step(c, &s, actions[k]);
  return total;
}

}  // namespace

TEST_CASE("horizon 1: the mean is E[cos theta0] = sin(b)/b, less the random policy's torque cost") {
  nasdqn::PendulumConfig c;
  c.horizon = 1;
  c.init_theta = 0.5f;
  c.init_omega = 0.3f;
  const double b = static_cast<double>(c.init_theta);
  const double e_cos = std::sin(b) / b;
  // No grid is involved at horizon 1, only the midpoint rule over Q = 64
  // points of width h = 2b/Q, whose sum of cosines has a closed form too:
  // sin(b)/b * (h/2) / sin(h/2), a relative h^2/24 = 1e-5 above the integral.
  const double half_h = b / 64.0;
  const double midpoint = e_cos * half_h / std::sin(half_h);
  const DpSolution sol = dp_solve(c, grid_of(8, 8));
  CHECK(dp_mean_return(sol, DpPolicy::kOptimal) == doctest::Approx(midpoint).epsilon(1e-12));
  CHECK(dp_mean_return(sol, DpPolicy::kOptimal) == doctest::Approx(e_cos).epsilon(2e-5));
  CHECK(dp_mean_return(sol, DpPolicy::kZeroTorque) == doctest::Approx(midpoint).epsilon(1e-12));
  // Actions 0 and 2 both pay lambda * tau_max^2; the average pays 2/3 of it.
  const double tau = static_cast<double>(c.max_torque);
  const double cost = static_cast<double>(c.torque_cost) * tau * tau * 2.0 / 3.0;
  CHECK(dp_mean_return(sol, DpPolicy::kRandom) == doctest::Approx(midpoint - cost).epsilon(1e-12));
}

TEST_CASE("horizon 2: the DP matches the best and the mean of the 9 action sequences") {
  nasdqn::PendulumConfig c;
  c.horizon = 2;
  // V_1 = cos(theta) on the grid; bilinear error in theta is <= h^2/8, with
  // h = 2 pi / 256 that is 7.5e-5.
  const DpSolution sol = dp_solve(c, grid_of(256, 33));
  const DpState states[] = {{0.05, -0.05}, {0.5, 0.5}, {-1.2, 3.0}, {3.0, 0.0}, {2.5, -7.9}, {-3.1, 8.0}};
  for (const DpState& s : states) {
    CAPTURE(s.theta);
    CAPTURE(s.omega);
    double best = -1e300, sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const int seq[2] = {a, b};
        const double ret = sequence_return(c, s, seq, 2);
        best = std::max(best, ret);
        sum += ret;
      }
    }
    CHECK(std::fabs(dp_value(sol, DpPolicy::kOptimal, s) - best) < 1e-4);
    CHECK(std::fabs(dp_value(sol, DpPolicy::kRandom, s) - sum / 9.0) < 1e-4);
    const int zero[2] = {1, 1};
    CHECK(dp_value(sol, DpPolicy::kZeroTorque, s) == sequence_return(c, s, zero, 2));
  }
}

TEST_CASE("the plant step in double follows the float plant") {
  nasdqn::PendulumConfig c;
  for (std::uint32_t a = 0; a < 3; ++a) {
    nasdqn::PendulumState fs;
    REQUIRE(nasdqn::pendulum_set_state(c, 0.7f, -1.5f, &fs).ok());
    DpState ds{static_cast<double>(fs.theta), static_cast<double>(fs.omega)};
    nasdqn::PendulumStep out;
    double reward = 0.0, f_reward = 0.0;
    for (int k = 0; k < 20; ++k) {
      reward += dp_step(c, &ds, static_cast<int>(a));
      REQUIRE(nasdqn::pendulum_step(c, &fs, a, &out).ok());
      f_reward += static_cast<double>(out.reward);
    }
    CHECK(ds.theta == doctest::Approx(static_cast<double>(fs.theta)).epsilon(1e-5));
    CHECK(ds.omega == doctest::Approx(static_cast<double>(fs.omega)).epsilon(1e-5));
    CHECK(reward == doctest::Approx(f_reward).epsilon(1e-5));
  }
}

TEST_CASE("refining the grid converges, and no policy beats the optimum") {
  nasdqn::PendulumConfig c;
  c.horizon = 40;
  c.init_theta = 0.5f;
  c.init_omega = 0.5f;
  const double v64 = mean_on(c, grid_of(64, 64, 16), DpPolicy::kOptimal);
  const double v128 = mean_on(c, grid_of(128, 128, 16), DpPolicy::kOptimal);
  const double v256 = mean_on(c, grid_of(256, 256, 16), DpPolicy::kOptimal);
  CAPTURE(v64);
  CAPTURE(v128);
  CAPTURE(v256);
  CHECK(std::fabs(v128 - v256) < std::fabs(v64 - v256));
  CHECK(std::fabs(v128 - v256) < 0.005 * v256);

  for (const float b : {0.1f, 0.5f}) {
    c.init_theta = b;
    c.init_omega = b;
    const DpSolution sol = dp_solve(c, grid_of(128, 128, 16));
    const double opt = dp_mean_return(sol, DpPolicy::kOptimal);
    CAPTURE(b);
    CHECK(dp_mean_return(sol, DpPolicy::kZeroTorque) <= opt);
    CHECK(dp_mean_return(sol, DpPolicy::kRandom) <= opt);
  }
}

TEST_CASE("dp_validate names bad grids and bad plants") {
  nasdqn::PendulumConfig c;
  std::string error;
  CHECK(dp_validate(c, DpGrid{}, &error));
  CHECK_FALSE(dp_validate(c, grid_of(3, 8), &error));
  CHECK(error.find("theta") != std::string::npos);
  CHECK_FALSE(dp_validate(c, grid_of(8, 2), &error));
  CHECK(error.find("omega") != std::string::npos);
  CHECK_FALSE(dp_validate(c, grid_of(8, 8, 0), &error));
  c.init_omega = 9.0f;  // beyond max_speed
  CHECK_FALSE(dp_validate(c, grid_of(8, 8), &error));
}

TEST_CASE("nasdqn optimal: a small run prints the verdict; bad input is one line and exit 2") {
  using namespace nasdqn_app_test;
  const Outcome ok = run_cli("optimal --grid 32 --set env.horizon=20", scratch_dir("optimal_ok"));
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("optimal mean return:") != std::string::npos);
  CHECK(ok.out.find("zero-torque mean return:") != std::string::npos);
  CHECK(ok.out.find("random-action mean return:") != std::string::npos);
  CHECK(ok.out.find("self-check ") != std::string::npos);

  const char* const bad[] = {
      "optimal --grid 0",
      "optimal --grid 4",
      "optimal --grid 5000",
      "optimal --grid x",
      "optimal --grid",
      "optimal --set env.init_theta=4",
      "optimal --set env.horizon=0",
      "optimal --set env.nonsense=1",
      "optimal --set dqn.gamma=0.5",
      "optimal --set",
      "optimal --bogus",
  };
  const std::string dir = scratch_dir("optimal_bad");
  for (const char* args : bad) {
    CAPTURE(args);
    const Outcome o = run_cli(args, dir);
    CHECK(o.exit_code == 2);
    CHECK(o.out.empty());
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  }
}
