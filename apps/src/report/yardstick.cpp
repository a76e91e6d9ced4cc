#include "report/yardstick.h"

#include <cmath>
#include <limits>
#include <mutex>

#include "common/param_table.h"
#include "nasdqn/config_fields.h"
#include "optimal/optimal_return.h"
#include "report/report_format.h"

namespace nasdqn_app {
namespace {

bool is_pendulum_field(const std::string& name) {
  const nasdqn::ConfigField* f = nasdqn::config_field_find(name.c_str());
  return f != nullptr && (f->plants >> static_cast<unsigned>(nasdqn::PlantKind::kPendulum) & 1u) != 0;
}

nasdqn::PendulumConfig pendulum_of(const ConfigParams& params) {
  nasdqn::TrainerConfig config;
  std::string ignored;
  for (const auto& kv : params) {
    if (is_pendulum_field(kv.first)) set_param(config, kv.first, kv.second, &ignored);
  }
  return config.plant.pendulum;
}

// Field by field, as the field table lists the pendulum's (their text is
// exact: nine digits read back as the float).
bool same_pendulum(const nasdqn::PendulumConfig& a, const nasdqn::PendulumConfig& b) {
  nasdqn::TrainerConfig ca, cb;
  ca.plant.pendulum = a;
  cb.plant.pendulum = b;
  std::size_t count = 0;
  const nasdqn::ConfigField* fields = nasdqn::config_fields(&count);
  for (std::size_t k = 0; k < count; ++k) {
    if (is_pendulum_field(fields[k].name) && get_param(ca, fields[k].name) != get_param(cb, fields[k].name)) {
      return false;
    }
  }
  return true;
}

Yardstick solve_yardstick(const nasdqn::PendulumConfig& env) {
  Yardstick y;
  const DpGrid grid;
  std::string ignored;
  if (!dp_validate(env, grid, &ignored)) return y;
  const DpSolution solution = dp_solve(env, grid);
  y.optimal = dp_mean_return(solution, DpPolicy::kOptimal);
  y.zero_torque = dp_mean_return(solution, DpPolicy::kZeroTorque);
  y.random_action = dp_mean_return(solution, DpPolicy::kRandom);
  y.known = true;
  return y;
}

// The yardstick is a pure function of the pendulum, and a study asks for
// each scenario's twice (its report, then the study report): the last few
// answers are kept for the life of the process.
struct YardstickMemo {
  static constexpr int kEntries = 8;
  std::mutex lock;
  nasdqn::PendulumConfig env[kEntries];
  Yardstick value[kEntries];
  int used = 0, next = 0;
  unsigned long solves = 0;
};

YardstickMemo& memo() {
  static YardstickMemo m;
  return m;
}

// The plant a run recorded; a file without the key is a pendulum run's.
std::string plant_of(const ConfigParams& params) {
  for (const auto& kv : params) {
    if (kv.first == "plant") return kv.second;
  }
  return "pendulum";
}

// The plant a run recorded, with its recorded parameters (those that do
// not parse keep their defaults; an invalid one, the defaults).
nasdqn::PlantSpec plant_spec_of(const ConfigParams& params) {
  nasdqn::TrainerConfig config;
  std::string ignored;
  for (const auto& kv : params) {
    const nasdqn::ConfigField* f = nasdqn::config_field_find(kv.first.c_str());
    if (f != nullptr && (f->plants != 0 || kv.first == "plant")) set_param(config, kv.first, kv.second, &ignored);
  }
  if (!nasdqn::plant_validate(config.plant).ok()) {
    const nasdqn::PlantKind kind = config.plant.kind;
    config.plant = nasdqn::PlantConfig{};
    config.plant.kind = kind;
  }
  return nasdqn::plant_spec(config.plant);
}

}  // namespace

bool is_pendulum_run(const ConfigParams& params) { return plant_of(params) == "pendulum"; }

Yardstick yardstick_of(const ConfigParams& params) {
  if (!is_pendulum_run(params)) return Yardstick{};  // no DP optimum: returns stay in the plant's units
  const nasdqn::PendulumConfig env = pendulum_of(params);
  YardstickMemo& m = memo();
  {
    std::lock_guard<std::mutex> hold(m.lock);
    for (int k = 0; k < m.used; ++k) {
      if (same_pendulum(m.env[k], env)) return m.value[k];
    }
  }
  const Yardstick y = solve_yardstick(env);  // outside the lock: seconds
  std::lock_guard<std::mutex> hold(m.lock);
  ++m.solves;
  m.env[m.next] = env;
  m.value[m.next] = y;
  m.next = (m.next + 1) % YardstickMemo::kEntries;
  if (m.used < YardstickMemo::kEntries) ++m.used;
  return y;
}

unsigned long yardstick_solves() {
  YardstickMemo& m = memo();
  std::lock_guard<std::mutex> hold(m.lock);
  return m.solves;
}

bool is_paper_pendulum(const ConfigParams& params) {
  return is_pendulum_run(params) && same_pendulum(pendulum_of(params), nasdqn::PendulumConfig{});
}

void adapt_threshold(const ConfigParams& params, const Yardstick& yardstick, ReportOptions* options) {
  if (!is_pendulum_run(params)) {
    // A Gymnasium plant: its reward threshold, as the plant describes it.
    const nasdqn::PlantSpec spec = plant_spec_of(params);
    const double best = static_cast<double>(spec.horizon) * static_cast<double>(spec.reward_max);
    if (!std::isfinite(spec.solved_return)) {
      // A plant outside the library that declared none: the best return
      // an episode can earn, which only a perfect run reaches.
      options->metrics.threshold = best;
      options->threshold_note = "The plant declares no reward threshold (solved_return), so the threshold is the "
                                "best return an episode can earn, horizon x reward_max = " + fmt_num(best) + ".";
      return;
    }
    options->metrics.threshold = static_cast<double>(spec.solved_return);
    options->gymnasium_id = spec.gymnasium_id;
    std::string note = (*spec.gymnasium_id != '\0' ? "The threshold is Gymnasium's reward threshold for " +
                                                         std::string(spec.gymnasium_id)
                                                   : std::string("The threshold is the plant's declared reward threshold")) +
                       ", " + fmt_num(static_cast<double>(spec.solved_return));
    if (best > 0.0) note += " (of the " + fmt_num(best) + " a time-limited episode can earn)";
    options->threshold_note = note + ".";
    return;
  }
  if (is_paper_pendulum(params) || !yardstick.known || !(yardstick.optimal > 0.0)) return;
  options->metrics.threshold = kThresholdFractionOfOptimal * yardstick.optimal;
  options->threshold_note = "The threshold " + fmt_num(options->metrics.threshold) + " is 75% of this pendulum's "
                            "optimal mean return " + fmt_num(yardstick.optimal) + " (the paper's 150 is 75% of the "
                            "optimum from its own starts, and out of reach or trivial on another pendulum).";
}

double percent_of_optimal(const Yardstick& y, double value) {
  if (!y.known || !std::isfinite(value) || !(y.optimal > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * value / y.optimal;
}

}  // namespace nasdqn_app
