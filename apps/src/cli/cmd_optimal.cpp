// `nasdqn optimal`: the pendulum's optimal, zero-torque and random-action
// expected returns by dynamic programming, checked by grid refinement.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/cli_common.h"
#include "nasdqn/policy.h"
#include "cli/commands.h"
#include "host/host.h"
#include "optimal/optimal_return.h"
#include "common/param_table.h"

namespace nasdqn_app {
namespace {

// The refinement check: the optimal mean on the half-size grid must land
// within this fraction of the full grid's. On the paper's scenarios each
// doubling of the grid shrinks the change 2.4-4x, so the full grid's error
// is below the difference the check measures.
constexpr double kSelfCheckTolerance = 0.005;

struct Means {
  double v[kDpPolicyCount];
  // The optimal V_0 averaged over the report's evaluation states: the
  // kEvaluationEpisodes starts of rng_for_stream(kEvaluationSeed,
  // kEvaluation) that every run's greedy_mean is measured on. Where the
  // return depends strongly on the start (swing-up), that fixed sample's
  // mean can lie well away from the box's.
  double optimal_on_evaluation_states = 0.0;
};

Means means_on(const nasdqn::PendulumConfig& env, std::uint32_t n) {
  DpGrid grid;
  grid.theta_nodes = n;
  grid.omega_nodes = n;
  const DpSolution sol = dp_solve(env, grid);
  Means m;
  for (int p = 0; p < kDpPolicyCount; ++p) m.v[p] = dp_mean_return(sol, static_cast<DpPolicy>(p));
  nasdqn::Rng rng = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  double sum = 0.0;
  for (std::uint32_t e = 0; e < nasdqn::kEvaluationEpisodes; ++e) {
    const nasdqn::PendulumState s = nasdqn::pendulum_reset(env, rng);
    sum += dp_value(sol, DpPolicy::kOptimal, DpState{static_cast<double>(s.theta), static_cast<double>(s.omega)});
  }
  m.optimal_on_evaluation_states = sum / static_cast<double>(nasdqn::kEvaluationEpisodes);
  return m;
}

constexpr int kOpt = static_cast<int>(DpPolicy::kOptimal);
constexpr int kZero = static_cast<int>(DpPolicy::kZeroTorque);
constexpr int kRand = static_cast<int>(DpPolicy::kRandom);

}  // namespace

int cmd_optimal(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  nasdqn::TrainerConfig config;  // only its env is used
  std::uint32_t n = DpGrid{}.theta_nodes;
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(
          "usage: nasdqn optimal [--set env.NAME=V ...] [--grid N]\n"
          "\n"
          "The pendulum's best achievable mean return over its initial-state box, by\n"
          "backward dynamic programming over a (theta, omega) grid in double precision\n"
          "(bilinear interpolation of the value at successor states), beside the mean\n"
          "returns of uniformly random actions (the same DP, averaging the actions) and\n"
          "of always-zero torque (exact rollouts). Computed on an N x N grid and again on\n"
          "an N/2 x N/2 grid; the self-check line says whether their optimal means agree\n"
          "within 0.5%.\n"
          "  --grid N          nodes per axis (default 1024, 8..4096; memory ~70 N^2 bytes)\n"
          "  --set env.NAME=V  a pendulum parameter (see nasdqn params), e.g. the recovery\n"
          "                    task: --set env.init_theta=0.5 --set env.init_omega=0.5\n",
          stdout);
      return kExitOk;
    }
    std::string v, error;
    bool missing = false;
    if (args.option("--grid", &v, &missing)) {
      if (missing || !parse_count("--grid", v, &n, &error)) return usage_error("optimal", missing ? "--grid needs a value" : error);
      if (n < 8 || n > 4096) return usage_error("optimal", "--grid must be 8 to 4096, got " + v);
    } else if (args.option("--set", &v, &missing)) {
      if (missing) return usage_error("optimal", "--set needs name=value");
      if (v.compare(0, 4, "env.") != 0) return usage_error("optimal", "only env.* parameters shape the plant, got '" + v + "'");
      if (!apply_set_arg(config, v, &error)) return usage_error("optimal", error);
    } else {
      return usage_error("optimal", "unknown option '" + args.peek() + "' (see nasdqn optimal --help)");
    }
  }
  const nasdqn::PendulumConfig& env = config.plant.pendulum;
  DpGrid grid;
  grid.theta_nodes = grid.omega_nodes = n;
  std::string error;
  if (!dp_validate(env, grid, &error)) return usage_error("optimal", error);

  const double start = nasdqn_host::monotonic_seconds();
  const Means fine = means_on(env, n);
  const Means coarse = means_on(env, n / 2);
  const double seconds = nasdqn_host::monotonic_seconds() - start;

  const double bt = static_cast<double>(env.init_theta), bw = static_cast<double>(env.init_omega);
  const auto range = [](const char* name, double b) {
    char buf[64];
    if (b > 0.0) {
      std::snprintf(buf, sizeof buf, "%s ~ U(-%g, %g)", name, b, b);
    } else {
      std::snprintf(buf, sizeof buf, "%s = 0", name);
    }
    return std::string(buf);
  };
  std::printf("initial state: %s rad, %s rad/s; horizon %u\n", range("theta0", bt).c_str(),
              range("omega0", bw).c_str(), env.horizon);
  std::printf("optimal mean return:       %.4f  (DP, %ux%u grid)\n", fine.v[kOpt], n, n);
  std::printf("zero-torque mean return:   %.4f  (exact rollouts)\n", fine.v[kZero]);
  std::printf("random-action mean return: %.4f  (DP policy evaluation, %ux%u grid)\n", fine.v[kRand], n, n);
  std::printf("optimal mean return on the %u evaluation states of greedy_mean: %.4f\n", nasdqn::kEvaluationEpisodes,
              fine.optimal_on_evaluation_states);
  std::printf("grid %ux%u: optimal %.4f  random %.4f\n", n, n, fine.v[kOpt], fine.v[kRand]);
  std::printf("grid %ux%u: optimal %.4f  random %.4f\n", n / 2, n / 2, coarse.v[kOpt], coarse.v[kRand]);
  const double scale = std::fabs(fine.v[kOpt]);
  const double d_opt = std::fabs(fine.v[kOpt] - coarse.v[kOpt]);
  const double d_rand = std::fabs(fine.v[kRand] - coarse.v[kRand]);
  // The random-action floor converges more slowly (it spends its time in
  // the swinging states diffusion smears most) and is reported, not judged.
  const double pct_opt = scale > 0.0 ? 100.0 * d_opt / scale : 0.0;
  if (d_opt <= kSelfCheckTolerance * scale) {
    std::printf("self-check passed: the grids' optimal means differ by %.4f (%.3f%%, limit 0.5%%); "
                "their random-action means by %.4f (not judged)\n",
                d_opt, pct_opt, d_rand);
  } else {
    std::printf("self-check FAILED: the grids' optimal means differ by %.4f (%.3f%%), more than 0.5%%; "
                "try a larger --grid\n",
                d_opt, pct_opt);
  }
  std::printf("time: %.2f s\n", seconds);
  return kExitOk;
}

}  // namespace nasdqn_app
