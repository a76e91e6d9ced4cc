#include "common/param_table.h"

#include <algorithm>

#include "common/text_parse.h"

namespace nasdqn_app {
namespace {

using nasdqn::Activation;
using nasdqn::TrainerConfig;

enum class Kind {
  kF32, kU32, kU64, kBool, kScoreRule, kTransferMode, kSpaceLayers, kSpaceUnits, kSpaceActivations, kLadder,
  kRaceNomination, kRaceRestart, kPlant, kOptimizer
};

struct Entry {
  const char* name;
  const char* help;
  Kind kind;
  float& (*f32)(TrainerConfig&);
  std::uint32_t& (*u32)(TrainerConfig&);
  bool& (*flag)(TrainerConfig&);
};

#define F32(NAME, FIELD, HELP) \
  Entry{NAME, HELP, Kind::kF32, [](TrainerConfig& c) -> float& { return c.FIELD; }, nullptr, nullptr}
#define U32(NAME, FIELD, HELP) \
  Entry{NAME, HELP, Kind::kU32, nullptr, [](TrainerConfig& c) -> std::uint32_t& { return c.FIELD; }, nullptr}
#define FLAG(NAME, FIELD, HELP) \
  Entry{NAME, HELP, Kind::kBool, nullptr, nullptr, [](TrainerConfig& c) -> bool& { return c.FIELD; }}
#define SPECIAL(NAME, KIND, HELP) Entry{NAME, HELP, KIND, nullptr, nullptr, nullptr}

const Entry kEntries[] = {
    U32("episodes", total_episodes, "episodes per run (default 2000)"),
    U32("interval", interval_episodes, "M, episodes between architecture updates (default 200)"),
    SPECIAL("seed", Kind::kU64, "master seed of one run (set per run by --seeds)"),
    F32("prune_keep_fraction", prune_keep_fraction, "replay fraction kept on a switch (default 0.25)"),
    FLAG("final_architecture_update", final_architecture_update,
         "run Algorithm 1's update after the last episode too (default true)"),
    U32("probe_states", probe_states, "Q-drift probe states (default 64)"),
    F32("probe_theta", probe_theta, "probe theta range +- (default 0.5 rad)"),
    F32("probe_omega", probe_omega, "probe omega range +- (default 1 rad/s)"),
    SPECIAL("plant", Kind::kPlant, "pendulum|cartpole, the built-in plant a run trains on (default pendulum)"),
    F32("env.gravity", plant.pendulum.gravity, "g (default 9.8)"),
    F32("env.mass", plant.pendulum.mass, "m (default 1)"),
    F32("env.length", plant.pendulum.length, "l (default 1)"),
    F32("env.dt", plant.pendulum.dt, "integration step (default 0.02 s)"),
    F32("env.max_speed", plant.pendulum.max_speed, "omega limit (default 8 rad/s)"),
    F32("env.max_torque", plant.pendulum.max_torque, "tau_max (default 2)"),
    F32("env.torque_cost", plant.pendulum.torque_cost, "lambda (default 0.001)"),
    U32("env.horizon", plant.pendulum.horizon, "T, steps per episode (default 200)"),
    F32("env.init_theta", plant.pendulum.init_theta, "theta0 ~ U(+-x) (default 0.1)"),
    F32("env.init_omega", plant.pendulum.init_omega, "omega0 ~ U(+-x) (default 0.1)"),
    F32("cartpole.gravity", plant.cartpole.gravity, "CartPole g (default 9.8)"),
    F32("cartpole.cart_mass", plant.cartpole.cart_mass, "CartPole cart mass (default 1 kg)"),
    F32("cartpole.pole_mass", plant.cartpole.pole_mass, "CartPole pole mass (default 0.1 kg)"),
    F32("cartpole.half_length", plant.cartpole.half_length, "CartPole half the pole's length (default 0.5 m)"),
    F32("cartpole.force", plant.cartpole.force, "CartPole push of either action (default 10 N)"),
    F32("cartpole.tau", plant.cartpole.tau, "CartPole seconds per step (default 0.02)"),
    FLAG("cartpole.semi_implicit", plant.cartpole.semi_implicit,
         "CartPole semi-implicit Euler instead of explicit (default false)"),
    F32("cartpole.x_threshold", plant.cartpole.x_threshold, "CartPole |x| that terminates (default 2.4 m)"),
    F32("cartpole.theta_threshold", plant.cartpole.theta_threshold,
        "CartPole |theta| that terminates (default 12 degrees, 0.20943951 rad)"),
    F32("cartpole.init_range", plant.cartpole.init_range, "CartPole start state U(+-x) on all four (default 0.05)"),
    U32("cartpole.horizon", plant.cartpole.horizon, "CartPole steps before truncation (default 500)"),
    F32("cartpole.probe_speed", plant.cartpole.probe_speed,
        "CartPole velocity range of the synthetic probe states (default 2)"),
    F32("dqn.gamma", dqn.gamma, "discount (default 0.99)"),
    U32("dqn.batch_size", dqn.batch_size, "minibatch (default 64)"),
    SPECIAL("dqn.optimizer", Kind::kOptimizer,
            "sgd|adam, the learner's step on the clipped gradients (default sgd, the paper's; race: sgd only)"),
    U32("dqn.replay_capacity", dqn.replay_capacity, "replay ring size (default 50000)"),
    U32("dqn.learning_starts", dqn.learning_starts, "updates start at this replay size (default 1000)"),
    U32("dqn.target_sync_steps", dqn.target_sync_steps, "target sync period in env steps (default 500)"),
    F32("dqn.learning_rate", dqn.learning_rate, "alpha, SGD (default 0.001)"),
    F32("dqn.grad_clip", dqn.grad_clip, "C, element-wise (default 1)"),
    F32("dqn.huber_delta", dqn.huber_delta, "Huber delta (default 1)"),
    F32("dqn.epsilon_start", dqn.epsilon_start, "epsilon-greedy start (default 1)"),
    F32("dqn.epsilon_decay", dqn.epsilon_decay, "per-episode factor (default 0.995)"),
    F32("dqn.epsilon_min", dqn.epsilon_min, "floor (default 0.01)"),
    FLAG("dqn.bootstrap_on_time_limit", dqn.bootstrap_on_time_limit, "bootstrap through T (default false)"),
    U32("dqn.finite_check_every", dqn.finite_check_every,
        "updates between scans of the parameters for NaN/Inf, >= 1 (default 1; also at every episode end)"),
    F32("controller.epsilon_start", controller.epsilon_start, "eps_0 (default 1)"),
    F32("controller.epsilon_decay", controller.epsilon_decay, "rho (default 0.95)"),
    F32("controller.epsilon_min", controller.epsilon_min, "eps_min (default 0.1)"),
    F32("controller.temperature", controller.temperature, "softmax tau (default 1.5)"),
    F32("controller.zscore_epsilon", controller.zscore_epsilon, "z-score eps (default 1e-8)"),
    U32("controller.top_k", controller.top_k, "C_best size (default 5)"),
    SPECIAL("controller.score_rule", Kind::kScoreRule, "latest|mean|best (default latest)"),
    SPECIAL("transfer.mode", Kind::kTransferMode,
            "overlap|preserve|distill|preserve+distill (default overlap, Algorithm 1)"),
    F32("transfer.distill_tolerance", transfer.distill_tolerance, "stop at this relative Q RMSE on the probes (default 0.01)"),
    F32("transfer.distill_agreement", transfer.distill_agreement, "and this greedy agreement on the probes (default 0.99)"),
    U32("transfer.distill_max_steps", transfer.distill_max_steps, "distillation step cap (default 2000)"),
    U32("transfer.distill_check_every", transfer.distill_check_every, "steps between probe checks (default 25)"),
    F32("transfer.distill_learning_rate", transfer.distill_learning_rate, "Adam step size (default 0.003)"),
    F32("transfer.distill_grad_clip", transfer.distill_grad_clip, "element-wise gradient clip (default 10)"),
    F32("transfer.distill_box_fraction", transfer.distill_box_fraction,
        "share of distillation states drawn from the probe box (default 0.5)"),
    F32("transfer.distill_advantage_weight", transfer.distill_advantage_weight,
        "weight of the advantage term of the distillation loss (default 30)"),
    FLAG("transfer.guard", transfer.guard, "refuse switches that stay above the drift bound (default false)"),
    F32("transfer.guard_max_relative_drift", transfer.guard_max_relative_drift,
        "the guard's bound on the relative Q RMSE (default 0.05)"),
    SPECIAL("space.layers", Kind::kSpaceLayers, "hidden layer counts (default 2,3,4)"),
    SPECIAL("space.units", Kind::kSpaceUnits, "units per layer (default 32,64,128)"),
    SPECIAL("space.activations", Kind::kSpaceActivations, "relu,tanh,leaky_relu (default all three)"),
    SPECIAL("grow.ladder", Kind::kLadder,
            "grow's shapes, smallest first, each step exact (default 2x32-relu,2x64-relu,3x64-relu,3x128-relu,4x128-relu)"),
    U32("grow.interval", grow.interval_episodes, "episodes between grow's checks (default 50)"),
    U32("grow.eval_episodes", grow.eval_episodes, "greedy episodes per check, 1..256 (default 30)"),
    U32("grow.patience", grow.patience, "checks without improvement that make a plateau, 0..16 (default 2)"),
    F32("grow.plateau_tolerance", grow.plateau_tolerance,
        "plateau/ceiling/helped tolerance, share of bound - random, [0, 1] (default 0.02)"),
    F32("grow.epsilon_on_growth", grow.epsilon_on_growth, "epsilon-greedy raised to at least this on a growth (default 0.3)"),
    FLAG("grow.stop_when_unhelped", grow.stop_when_unhelped,
         "stop growing once a growth did not help (default false)"),
    F32("deploy.smallest_within", deploy.smallest_within,
        "grow, race: deploy the smallest kept network (race: final candidate) within X% of the best's gain over "
        "random, 0 = off (default 0)"),
    FLAG("deploy.best_evaluated", deploy.best_evaluated,
         "grow, race: deploy the best-evaluated kept network (race: final candidate) (default false)"),
    U32("race.challengers", race.challengers, "K, challengers racing beside the incumbent, 0..4 (default 3)"),
    U32("race.interval", race.interval_episodes, "episodes between the race's evaluations (default 200)"),
    U32("race.eval_episodes", race.eval_episodes, "greedy episodes per candidate and evaluation, 1..256 (default 30)"),
    SPECIAL("race.nomination", Kind::kRaceNomination,
            "learned|uniform, who nominates the challengers (the agent sets it: race learned, random-race uniform)"),
    SPECIAL("race.restart", Kind::kRaceRestart,
            "distill|scratch, a nominee starts from the incumbent by preserve+distill or fresh (default distill)"),
    F32("select.cost_weight", select.cost_weight,
        "race: return given up per 1,000 multiply-accumulates per action in a candidate's score, >= 0 (default 0)"),
};

#undef F32
#undef U32
#undef FLAG
#undef SPECIAL

const Entry* find(const std::string& name) {
  for (const Entry& e : kEntries) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

const char* rule_name(nasdqn::ScoreRule r) {
  switch (r) {
    case nasdqn::ScoreRule::kLatest: return "latest";
    case nasdqn::ScoreRule::kMean: return "mean";
    case nasdqn::ScoreRule::kBest: return "best";
  }
  return "latest";
}


// The factor lists of a cartesian space, in first-appearance order.
struct Factors {
  std::vector<std::uint16_t> layers, units;
  std::vector<Activation> acts;
};

Factors factors_of(const nasdqn::SearchSpace& s) {
  Factors f;
  for (std::uint16_t k = 0; k < s.size; ++k) {
    const nasdqn::ArchConfig& c = s.configs[k];
    if (std::find(f.layers.begin(), f.layers.end(), c.layers) == f.layers.end()) f.layers.push_back(c.layers);
    if (std::find(f.units.begin(), f.units.end(), c.units) == f.units.end()) f.units.push_back(c.units);
    if (std::find(f.acts.begin(), f.acts.end(), c.activation) == f.acts.end()) f.acts.push_back(c.activation);
  }
  return f;
}

bool rebuild_space(TrainerConfig& c, const Factors& f, std::string* error) {
  const std::size_t n = f.layers.size() * f.units.size() * f.acts.size();
  if (n == 0 || n > nasdqn::kMaxSearchSpace) {
    *error = "the search space must hold 1..64 configurations";
    return false;
  }
  c.space = nasdqn::cartesian_search_space(f.layers.data(), f.layers.size(), f.units.data(), f.units.size(),
                                           f.acts.data(), f.acts.size());
  return true;
}

bool parse_u16_list(const std::string& value, std::vector<std::uint16_t>* out) {
  std::vector<std::string> items;
  if (!split_list(value, &items)) return false;
  out->clear();
  for (const std::string& item : items) {
    std::uint32_t v = 0;
    if (!parse_u32(item, &v) || v == 0 || v > 65535) return false;
    out->push_back(static_cast<std::uint16_t>(v));
  }
  return true;
}

// "2x32-relu,2x64-relu": shapes as arch_name writes them.
bool parse_ladder(const std::string& value, nasdqn::ArchLadder* out) {
  std::vector<std::string> items;
  if (!split_list(value, &items) || items.empty() || items.size() > nasdqn::kMaxLadderRungs) return false;
  nasdqn::ArchLadder ladder{};
  for (const std::string& item : items) {
    if (!parse_arch_name(item, &ladder.rungs[ladder.size])) return false;
    ladder.size += 1u;
  }
  *out = ladder;
  return true;
}

std::string ladder_text(const nasdqn::ArchLadder& ladder) {
  std::string s;
  for (std::uint16_t k = 0; k < ladder.size; ++k) {
    char name[32];
    nasdqn::arch_name(ladder.rungs[k], name, sizeof name);
    s += (k ? "," : "") + std::string(name);
  }
  return s;
}

template <typename T>
std::string join(const std::vector<T>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + std::to_string(v[k]);
  return s;
}

}  // namespace

std::vector<ParamInfo> list_params() {
  std::vector<ParamInfo> out;
  for (const Entry& e : kEntries) out.push_back(ParamInfo{e.name, e.help});
  return out;
}

bool set_param(TrainerConfig& c, const std::string& name, const std::string& value, std::string* error) {
  const Entry* e = find(name);
  if (e == nullptr) {
    *error = "unknown parameter '" + name + "' (see --help for the list)";
    return false;
  }
  const std::string bad = "malformed value '" + value + "' for " + name;
  switch (e->kind) {
    case Kind::kF32: {
      float v = 0;
      if (!parse_f32(value, &v)) { *error = bad; return false; }
      e->f32(c) = v;
      return true;
    }
    case Kind::kU32: {
      std::uint32_t v = 0;
      if (!parse_u32(value, &v)) { *error = bad; return false; }
      e->u32(c) = v;
      return true;
    }
    case Kind::kU64: {
      std::uint64_t v = 0;
      if (!parse_u64(value, &v)) { *error = bad; return false; }
      c.seed = v;
      return true;
    }
    case Kind::kBool: {
      bool v = false;
      if (!parse_bool(value, &v)) { *error = bad; return false; }
      e->flag(c) = v;
      return true;
    }
    case Kind::kScoreRule:
      if (value == "latest") c.controller.score_rule = nasdqn::ScoreRule::kLatest;
      else if (value == "mean") c.controller.score_rule = nasdqn::ScoreRule::kMean;
      else if (value == "best") c.controller.score_rule = nasdqn::ScoreRule::kBest;
      else { *error = bad + " (latest, mean or best)"; return false; }
      return true;
    case Kind::kTransferMode:
      for (int m = 0; m < nasdqn::kTransferModeCount; ++m) {
        const auto mode = static_cast<nasdqn::TransferMode>(m);
        if (value == nasdqn::transfer_mode_name(mode)) {
          c.transfer.mode = mode;
          return true;
        }
      }
      *error = bad + " (overlap, preserve, distill or preserve+distill)";
      return false;
    case Kind::kSpaceLayers:
    case Kind::kSpaceUnits: {
      Factors f = factors_of(c.space);
      std::vector<std::uint16_t>& target = e->kind == Kind::kSpaceLayers ? f.layers : f.units;
      if (!parse_u16_list(value, &target)) { *error = bad; return false; }
      return rebuild_space(c, f, error);
    }
    case Kind::kSpaceActivations: {
      Factors f = factors_of(c.space);
      std::vector<std::string> items;
      if (!split_list(value, &items)) { *error = bad; return false; }
      f.acts.clear();
      for (const std::string& item : items) {
        Activation a;
        if (!parse_activation(item, &a)) { *error = bad + " (relu, tanh, leaky_relu)"; return false; }
        f.acts.push_back(a);
      }
      return rebuild_space(c, f, error);
    }
    case Kind::kLadder: {
      nasdqn::ArchLadder ladder;
      if (!parse_ladder(value, &ladder)) {
        *error = bad + " (1..8 shapes such as 2x32-relu,2x64-relu)";
        return false;
      }
      const nasdqn::Status s = nasdqn::arch_ladder_validate(ladder);
      if (!s.ok()) {
        *error = "grow.ladder=" + value + ": " + s.message;
        return false;
      }
      c.grow.ladder = ladder;
      return true;
    }
    case Kind::kRaceNomination:
      if (value == "learned") c.race.nomination = nasdqn::RaceNomination::kLearned;
      else if (value == "uniform") c.race.nomination = nasdqn::RaceNomination::kUniform;
      else { *error = bad + " (learned or uniform)"; return false; }
      return true;
    case Kind::kOptimizer:
      if (value == "sgd") c.dqn.optimizer = nasdqn::DqnOptimizer::kSgd;
      else if (value == "adam") c.dqn.optimizer = nasdqn::DqnOptimizer::kAdam;
      else { *error = bad + " (sgd or adam)"; return false; }
      return true;
    case Kind::kPlant:
      if (!nasdqn::plant_from_name(value.c_str(), &c.plant.kind)) {
        *error = bad + " (pendulum or cartpole)";
        return false;
      }
      return true;
    case Kind::kRaceRestart:
      if (value == "distill") c.race.restart = nasdqn::RaceRestart::kDistill;
      else if (value == "scratch") c.race.restart = nasdqn::RaceRestart::kScratch;
      else { *error = bad + " (distill or scratch)"; return false; }
      return true;
  }
  *error = bad;
  return false;
}

bool apply_set_arg(TrainerConfig& c, const std::string& arg, std::string* error) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--set takes name=value, got '" + arg + "'";
    return false;
  }
  return set_param(c, arg.substr(0, eq), arg.substr(eq + 1), error);
}

std::string get_param(const TrainerConfig& config, const std::string& name) {
  const Entry* e = find(name);
  if (e == nullptr) return "";
  TrainerConfig& c = const_cast<TrainerConfig&>(config);  // accessors are shared with set
  switch (e->kind) {
    case Kind::kF32: return format_float(e->f32(c));
    case Kind::kU32: return std::to_string(e->u32(c));
    case Kind::kU64: return std::to_string(c.seed);
    case Kind::kBool: return e->flag(c) ? "true" : "false";
    case Kind::kScoreRule: return rule_name(c.controller.score_rule);
    case Kind::kTransferMode: return nasdqn::transfer_mode_name(c.transfer.mode);
    case Kind::kSpaceLayers: return join(factors_of(c.space).layers);
    case Kind::kSpaceUnits: return join(factors_of(c.space).units);
    case Kind::kSpaceActivations: {
      std::string s;
      for (Activation a : factors_of(c.space).acts) s += (s.empty() ? "" : ",") + std::string(nasdqn::activation_name(a));
      return s;
    }
    case Kind::kLadder: return ladder_text(c.grow.ladder);
    case Kind::kRaceNomination: return nasdqn::race_nomination_name(c.race.nomination);
    case Kind::kRaceRestart: return nasdqn::race_restart_name(c.race.restart);
    case Kind::kPlant: return nasdqn::plant_name(c.plant.kind);
    case Kind::kOptimizer: return nasdqn::dqn_optimizer_name(c.dqn.optimizer);
  }
  return "";
}

std::string params_json_members(const TrainerConfig& config, const std::string& indent) {
  std::string out;
  const bool pendulum = config.plant.kind == nasdqn::PlantKind::kPendulum;
  for (const Entry& e : kEntries) {
    if (e.kind == Kind::kU64) continue;  // the seed is per run
    // A pendulum run's file is what it was before other plants existed:
    // no plant key, no other plant's parameters.
    const bool other_plant = e.kind == Kind::kPlant || std::string(e.name).compare(0, 9, "cartpole.") == 0;
    if (pendulum && other_plant) continue;
    // Likewise the optimizer while it is the paper's SGD.
    if (e.kind == Kind::kOptimizer && config.dqn.optimizer == nasdqn::DqnOptimizer::kSgd) continue;
    const std::string v = get_param(config, e.name);
    const bool quoted = e.kind == Kind::kScoreRule || e.kind == Kind::kTransferMode || e.kind == Kind::kSpaceLayers ||
                        e.kind == Kind::kSpaceUnits || e.kind == Kind::kSpaceActivations ||
                        e.kind == Kind::kLadder || e.kind == Kind::kRaceNomination || e.kind == Kind::kRaceRestart ||
                        e.kind == Kind::kPlant || e.kind == Kind::kOptimizer;
    if (!out.empty()) out += ",\n";
    out += indent + "\"" + e.name + "\": " + (quoted ? "\"" + v + "\"" : v);
  }
  return out;
}

bool parse_arch_name(const std::string& s, nasdqn::ArchConfig* out) {
  const std::size_t x = s.find('x');
  const std::size_t dash = s.find('-');
  if (x == std::string::npos || dash == std::string::npos || dash < x) return false;
  std::uint32_t layers = 0, units = 0;
  Activation a;
  if (!parse_u32(s.substr(0, x), &layers) || !parse_u32(s.substr(x + 1, dash - x - 1), &units) ||
      !parse_activation(s.substr(dash + 1), &a) || layers < 1 || layers > nasdqn::kMaxHiddenLayers || units < 1 ||
      units > nasdqn::kMaxUnits) {
    return false;
  }
  *out = nasdqn::ArchConfig{static_cast<std::uint16_t>(layers), static_cast<std::uint16_t>(units), a};
  return true;
}

bool parse_activation(const std::string& s, Activation* out) {
  if (s == "relu") { *out = Activation::kRelu; return true; }
  if (s == "tanh") { *out = Activation::kTanh; return true; }
  if (s == "leaky_relu" || s == "lrelu") { *out = Activation::kLeakyRelu; return true; }
  return false;
}

}  // namespace nasdqn_app
