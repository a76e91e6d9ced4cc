#include "optimal/optimal_return.h"

#include <algorithm>
#include <cmath>

namespace nasdqn_app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647692;
constexpr int kActions = nasdqn::kActionCount;
constexpr int kZeroTorqueAction = 1;  // tau = (a - 1) * max_torque
constexpr int kOpt = static_cast<int>(DpPolicy::kOptimal);
constexpr int kRand = static_cast<int>(DpPolicy::kRandom);

double wrap_pi(double theta) {
  // One step moves theta by at most max_speed * dt, so each loop runs at
  // most once on successor states.
  while (theta > kPi) theta -= kTwoPi;
  while (theta <= -kPi) theta += kTwoPi;
  return theta;
}

// Where a state falls on the grid: the lower-left node and the fractions
// towards the next node on each axis. The value arrays carry a ghost row
// (theta node n repeats node 0), so the upper theta neighbour is always
// idx + omega_nodes and the hot loop never tests for the wrap.
struct Cell {
  std::int32_t idx;
  double ft;  // towards the next theta node, [0, 1]
  double fw;  // towards the next omega node, [0, 1]
};

Cell locate(const nasdqn::PendulumConfig& c, const DpGrid& g, DpState s) {
  const double nt = static_cast<double>(g.theta_nodes);
  const double w = static_cast<double>(c.max_speed);
  const double u = (s.theta + kPi) * (nt / kTwoPi);
  const double v = (s.omega + w) * (static_cast<double>(g.omega_nodes - 1) / (2.0 * w));
  int i = static_cast<int>(std::floor(u));
  int j = static_cast<int>(std::floor(v));
  double ft = u - static_cast<double>(i);
  // theta = pi lands exactly on node n, which is node 0; rounding can put a
  // value a hair outside either end, where the nearest node is right.
  if (i >= static_cast<int>(g.theta_nodes)) i -= static_cast<int>(g.theta_nodes);
  if (i < 0) i += static_cast<int>(g.theta_nodes);
  j = std::min(std::max(j, 0), static_cast<int>(g.omega_nodes) - 2);
  double fw = v - static_cast<double>(j);
  ft = std::min(std::max(ft, 0.0), 1.0);
  fw = std::min(std::max(fw, 0.0), 1.0);
  Cell cell;
  cell.idx = static_cast<std::int32_t>(i * static_cast<int>(g.omega_nodes) + j);
  cell.ft = ft;
  cell.fw = fw;
  return cell;
}

inline double interpolate(const double* v, std::int32_t stride, std::int32_t idx, double ft, double fw) {
  const double lo = v[idx] + fw * (v[idx + 1] - v[idx]);
  const double hi = v[idx + stride] + fw * (v[idx + stride + 1] - v[idx + stride]);
  return lo + ft * (hi - lo);
}

double backup(DpPolicy policy, const double q[kActions]) {
  switch (policy) {
    case DpPolicy::kOptimal:
      return std::max(q[0], std::max(q[1], q[2]));
    case DpPolicy::kZeroTorque:
      return q[kZeroTorqueAction];
    case DpPolicy::kRandom:
      return (q[0] + q[1] + q[2]) / 3.0;
  }
  return q[kZeroTorqueAction];
}

// Successor location of every (node, action) pair. The plant is
// time-invariant, so this is computed once and the T-1 sweeps are gathers.
// The fractions are stored as float: their relative error (~6e-8) is far
// below the grid's (the means agree with double fractions to 4 decimals),
// and 12 bytes instead of 20 an entry keeps the default grid's table at
// 38 MB.
struct Successor {
  std::int32_t idx;
  float ft, fw;
};
using Successors = std::vector<Successor>;  // [node * kActions + action]

Successors successors(const nasdqn::PendulumConfig& c, const DpGrid& g) {
  const std::size_t nodes = static_cast<std::size_t>(g.theta_nodes) * g.omega_nodes;
  Successors s(nodes * kActions);
  const double w = static_cast<double>(c.max_speed);
  for (std::uint32_t i = 0; i < g.theta_nodes; ++i) {
    for (std::uint32_t j = 0; j < g.omega_nodes; ++j) {
      const std::size_t node = static_cast<std::size_t>(i) * g.omega_nodes + j;
      for (int a = 0; a < kActions; ++a) {
        DpState st;
        st.theta = -kPi + kTwoPi * static_cast<double>(i) / static_cast<double>(g.theta_nodes);
        st.omega = -w + 2.0 * w * static_cast<double>(j) / static_cast<double>(g.omega_nodes - 1);
        dp_step(c, &st, a);
        const Cell cell = locate(c, g, st);
        Successor& out = s[node * kActions + static_cast<std::size_t>(a)];
        out.idx = cell.idx;
        out.ft = static_cast<float>(cell.ft);
        out.fw = static_cast<float>(cell.fw);
      }
    }
  }
  return s;
}

void copy_ghost_row(const DpGrid& g, std::vector<double>* v) {
  std::copy(v->begin(), v->begin() + g.omega_nodes,
            v->begin() + static_cast<std::ptrdiff_t>(g.theta_nodes) * g.omega_nodes);
}

}  // namespace

double dp_step(const nasdqn::PendulumConfig& c, DpState* s, int action) {
  const auto d = [](float x) { return static_cast<double>(x); };
  const double max_torque = d(c.max_torque), torque_cost = d(c.torque_cost);
  const double g = d(c.gravity), m = d(c.mass), l = d(c.length), dt = d(c.dt), w = d(c.max_speed);
  const double tau = static_cast<double>(action - 1) * max_torque;
  const double reward = std::cos(s->theta) - torque_cost * (tau * tau);
  const double angular_accel = (g / l) * std::sin(s->theta) + tau / (m * (l * l));
  double omega = s->omega + angular_accel * dt;
  if (omega > w) omega = w;
  if (omega < -w) omega = -w;
  s->omega = omega;
  s->theta = wrap_pi(s->theta + omega * dt);
  return reward;
}

bool dp_validate(const nasdqn::PendulumConfig& config, const DpGrid& grid, std::string* error) {
  const nasdqn::Status s = nasdqn::pendulum_validate(config);
  if (!s.ok()) {
    *error = s.message;
    return false;
  }
  // 4096 a side is 16.8M nodes, 1.2 GB and over a minute: the most a host
  // run should ask for, and far inside int32 flat indices.
  constexpr std::uint32_t kMaxNodes = 4096;
  if (grid.theta_nodes < 4 || grid.theta_nodes > kMaxNodes) {
    *error = "the theta grid needs 4 to 4096 nodes";
    return false;
  }
  if (grid.omega_nodes < 3 || grid.omega_nodes > kMaxNodes) {
    *error = "the omega grid needs 3 to 4096 nodes";
    return false;
  }
  if (grid.quadrature < 1 || grid.quadrature > 4096) {
    *error = "the quadrature needs 1 to 4096 points per axis";
    return false;
  }
  return true;
}

DpSolution dp_solve(const nasdqn::PendulumConfig& config, const DpGrid& grid) {
  DpSolution sol;
  sol.config = config;
  sol.grid = grid;
  if (config.horizon <= 1) return sol;  // V_1 = V_T = 0: nothing on a grid

  const Successors succ = successors(config, grid);
  const std::int32_t stride = static_cast<std::int32_t>(grid.omega_nodes);
  const std::size_t nodes = static_cast<std::size_t>(grid.theta_nodes) * grid.omega_nodes;
  const std::size_t with_ghost = nodes + grid.omega_nodes;
  std::vector<double> cos_row(grid.theta_nodes);
  for (std::uint32_t i = 0; i < grid.theta_nodes; ++i) {
    cos_row[i] = std::cos(-kPi + kTwoPi * static_cast<double>(i) / static_cast<double>(grid.theta_nodes));
  }
  double penalty[kActions];
  for (int a = 0; a < kActions; ++a) {
    const double tau = static_cast<double>(a - 1) * static_cast<double>(config.max_torque);
    penalty[a] = static_cast<double>(config.torque_cost) * (tau * tau);
  }

  std::vector<double> next[kDpPolicyCount], cur[kDpPolicyCount];
  for (int p : {kOpt, kRand}) {
    next[p].assign(with_ghost, 0.0);  // V_T = 0
    cur[p].assign(with_ghost, 0.0);
  }
  // V_t for t = T-1 down to 1; both policies in one pass so the successor
  // tables (the bulk of the memory traffic) stream once per step.
  for (std::uint32_t t = config.horizon - 1; t >= 1; --t) {
    const double* vo = next[kOpt].data();
    const double* vr = next[kRand].data();
    double* out_o = cur[kOpt].data();
    double* out_r = cur[kRand].data();
    for (std::uint32_t i = 0; i < grid.theta_nodes; ++i) {
      const double r0 = cos_row[i];
      const std::size_t row = static_cast<std::size_t>(i) * grid.omega_nodes;
      for (std::size_t node = row; node < row + grid.omega_nodes; ++node) {
        const Successor* s = &succ[node * kActions];
        double q_opt[kActions], q_rand[kActions];
        for (int a = 0; a < kActions; ++a) {
          const double r = r0 - penalty[a];
          const double ft = static_cast<double>(s[a].ft), fw = static_cast<double>(s[a].fw);
          q_opt[a] = r + interpolate(vo, stride, s[a].idx, ft, fw);
          q_rand[a] = r + interpolate(vr, stride, s[a].idx, ft, fw);
        }
        out_o[node] = backup(DpPolicy::kOptimal, q_opt);
        out_r[node] = backup(DpPolicy::kRandom, q_rand);
      }
    }
    for (int p : {kOpt, kRand}) {
      copy_ghost_row(grid, &cur[p]);
      next[p].swap(cur[p]);
    }
  }
  for (int p : {kOpt, kRand}) sol.v1[p] = std::move(next[p]);
  return sol;
}

double dp_value(const DpSolution& sol, DpPolicy policy, DpState state) {
  if (policy == DpPolicy::kZeroTorque) {
    double total = 0.0;
    for (std::uint32_t t = 0; t < sol.config.horizon; ++t) total += dp_step(sol.config, &state, kZeroTorqueAction);
    return total;
  }
  const std::vector<double>& v1 = sol.v1[static_cast<int>(policy)];
  double q[kActions];
  for (int a = 0; a < kActions; ++a) {
    DpState s = state;
    q[a] = dp_step(sol.config, &s, a);
    if (!v1.empty()) {
      const Cell cell = locate(sol.config, sol.grid, s);
      q[a] += interpolate(v1.data(), static_cast<std::int32_t>(sol.grid.omega_nodes), cell.idx, cell.ft, cell.fw);
    }
  }
  return backup(policy, q);
}

double dp_mean_return(const DpSolution& sol, DpPolicy policy) {
  const double bt = static_cast<double>(sol.config.init_theta);
  const double bw = static_cast<double>(sol.config.init_omega);
  // A zero-width axis needs one point; the other then gets the whole budget
  // of quadrature^2 points (a 1-D rough integrand, e.g. the swing-up's full
  // circle of angles, is cheap to sample finely).
  const std::uint32_t q = sol.grid.quadrature;
  std::uint32_t nt = bt > 0.0 ? q : 1u;
  std::uint32_t nw = bw > 0.0 ? q : 1u;
  if (bt > 0.0 && !(bw > 0.0)) nt = q * q;
  if (bw > 0.0 && !(bt > 0.0)) nw = q * q;
  double total = 0.0;
  for (std::uint32_t i = 0; i < nt; ++i) {
    double row = 0.0;
    for (std::uint32_t j = 0; j < nw; ++j) {
      DpState s;
      // Midpoints of nt equal parts of [-b, b]; theta0 = +-pi wraps to the
      // same state, so a full-circle box is still covered evenly.
      s.theta = wrap_pi(-bt + bt * (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(nt));
      s.omega = -bw + bw * (2.0 * static_cast<double>(j) + 1.0) / static_cast<double>(nw);
      row += dp_value(sol, policy, s);
    }
    total += row / static_cast<double>(nw);
  }
  return total / static_cast<double>(nt);
}

}  // namespace nasdqn_app
