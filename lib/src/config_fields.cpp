#include "nasdqn/config_fields.h"

#include "names_equal.h"

#include <cstddef>

#include "nasdqn/nasdqn.h"

namespace nasdqn {
namespace {

// An enum field is read and written through its one byte.
static_assert(sizeof(AgentKind) == 1 && sizeof(ScoreRule) == 1 && sizeof(TransferMode) == 1 &&
                  sizeof(RaceNomination) == 1 && sizeof(RaceRestart) == 1 && sizeof(PlantKind) == 1 &&
                  sizeof(DqnOptimizer) == 1,
              "enum fields are one byte");

constexpr std::uint8_t agent_bit(AgentKind a) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(a)); }
constexpr std::uint8_t plant_bit(PlantKind p) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(p)); }

constexpr std::uint8_t kGrowOnly = agent_bit(AgentKind::kGrow);
constexpr std::uint8_t kRaceOnly = agent_bit(AgentKind::kRace);
constexpr std::uint8_t kKeepers = kGrowOnly | kRaceOnly;  // agents that keep networks to deploy
constexpr std::uint8_t kFixedOnly = agent_bit(AgentKind::kFixed);
constexpr std::uint8_t kSearchers =  // the agents whose networks come from `space`
    agent_bit(AgentKind::kNasDqn) | agent_bit(AgentKind::kRandomNas) | kRaceOnly;
constexpr std::uint8_t kPendulum = plant_bit(PlantKind::kPendulum);
constexpr std::uint8_t kCartPole = plant_bit(PlantKind::kCartPole);
constexpr std::uint8_t kMountainCar = plant_bit(PlantKind::kMountainCar);
constexpr std::uint8_t kAcrobot = plant_bit(PlantKind::kAcrobot);
constexpr std::uint8_t kExternal = plant_bit(PlantKind::kExternal);

// A field as most are: settable, stored, always in config.json, read by
// every agent, no C member.
constexpr ConfigField field(const char* name, FieldType type, const char* help, void* (*at)(TrainerConfig&)) {
  return ConfigField{name, type, help, at, nullptr, 0, true, true, FieldInFile::kAlways, 0, 0, "", -1};
}

// The modifiers of the few that differ.
constexpr ConfigField named(ConfigField f, const char* (*enum_name)(std::uint8_t), int count) {
  f.enum_name = enum_name;
  f.enum_count = static_cast<std::uint8_t>(count);
  return f;
}
constexpr ConfigField in_c(ConfigField f, std::size_t offset) {
  f.c_offset = static_cast<std::int16_t>(offset);
  return f;
}
constexpr ConfigField for_agents(ConfigField f, std::uint8_t agents) {
  f.agents = agents;
  return f;
}
constexpr ConfigField of_plant(ConfigField f, std::uint8_t plants, FieldInFile in_file) {
  f.plants = plants;
  f.in_file = in_file;
  return f;
}
constexpr ConfigField in_file(ConfigField f, FieldInFile where) {
  f.in_file = where;
  return f;
}
constexpr ConfigField absent_means(ConfigField f, const char* value) {
  f.absent_value = value;
  return f;
}
// A parameter of the pendulum (in every run's file, as before other plants
// existed) or of another plant (in that plant's runs' files only).
constexpr ConfigField pendulum(ConfigField f) { return of_plant(f, kPendulum, FieldInFile::kAlways); }
constexpr ConfigField cartpole(ConfigField f) { return of_plant(f, kCartPole, FieldInFile::kIfPlant); }
constexpr ConfigField mountain_car(ConfigField f) { return of_plant(f, kMountainCar, FieldInFile::kIfPlant); }
constexpr ConfigField acrobot(ConfigField f) { return of_plant(f, kAcrobot, FieldInFile::kIfPlant); }
constexpr ConfigField external(ConfigField f) { return of_plant(f, kExternal, FieldInFile::kIfPlant); }
// Decided by the agent preset, never by name.
constexpr ConfigField preset(ConfigField f) {
  f.settable = false;
  f.in_file = FieldInFile::kNever;
  return f;
}
// A view of another field: set and shown, not stored.
constexpr ConfigField view(ConfigField f) {
  f.stored = false;
  return f;
}

#define AT(MEMBER) [](TrainerConfig& c) -> void* { return &c.MEMBER; }
#define NAMES(TYPE, FN) [](std::uint8_t v) { return FN(static_cast<TYPE>(v)); }
#define C_AT(MEMBER) offsetof(nasdqn_trainer_config, MEMBER)

using T = FieldType;

constexpr ConfigField kFields[] = {
    preset(field("agent", T::kEnum, "the agent kind", AT(agent))),
    for_agents(preset(field("fixed_arch", T::kArch, "the fixed agent's shape", AT(fixed_arch))), kFixedOnly),
    for_agents(preset(field("space", T::kSpace, "the search space, every configuration", AT(space))), kSearchers),
    in_c(field("episodes", T::kU32, "episodes per run", AT(total_episodes)), C_AT(total_episodes)),
    in_c(field("interval", T::kU32, "M, episodes between architecture updates", AT(interval_episodes)),
         C_AT(interval_episodes)),
    in_file(in_c(field("seed", T::kU64, "master seed of one run (set per run by --seeds)", AT(seed)), C_AT(seed)),
            FieldInFile::kNever),
    field("prune_keep_fraction", T::kF32, "replay fraction kept on a switch, [0, 1]", AT(prune_keep_fraction)),
    field("final_architecture_update", T::kBool, "run Algorithm 1's update after the last episode too",
          AT(final_architecture_update)),
    in_c(field("probe_states", T::kU32, "Q-drift probe states, 1..1024", AT(probe_states)), C_AT(probe_states)),
    field("probe_theta", T::kF32, "pendulum probe theta range +-, rad", AT(probe_theta)),
    field("probe_omega", T::kF32, "pendulum probe omega range +-, rad/s", AT(probe_omega)),
    in_c(in_file(named(field("plant", T::kEnum, "the built-in plant a run trains on", AT(plant.kind)),
                       NAMES(PlantKind, plant_name), kPlantKindCount),
                 FieldInFile::kIfNotDefault),
         C_AT(plant)),
    pendulum(field("env.gravity", T::kF32, "pendulum g, m/s^2", AT(plant.pendulum.gravity))),
    pendulum(field("env.mass", T::kF32, "pendulum m, kg", AT(plant.pendulum.mass))),
    pendulum(field("env.length", T::kF32, "pendulum l, m", AT(plant.pendulum.length))),
    pendulum(field("env.dt", T::kF32, "pendulum integration step, s", AT(plant.pendulum.dt))),
    pendulum(field("env.max_speed", T::kF32, "pendulum omega limit, rad/s", AT(plant.pendulum.max_speed))),
    pendulum(field("env.max_torque", T::kF32, "pendulum tau_max, N m", AT(plant.pendulum.max_torque))),
    pendulum(field("env.torque_cost", T::kF32, "pendulum lambda, the torque's share of the cost",
                   AT(plant.pendulum.torque_cost))),
    in_c(pendulum(field("env.horizon", T::kU32, "pendulum T, steps per episode", AT(plant.pendulum.horizon))),
         C_AT(horizon)),
    pendulum(field("env.init_theta", T::kF32, "pendulum theta0 ~ U(+-x), rad", AT(plant.pendulum.init_theta))),
    pendulum(field("env.init_omega", T::kF32, "pendulum omega0 ~ U(+-x), rad/s", AT(plant.pendulum.init_omega))),
    cartpole(field("cartpole.gravity", T::kF32, "CartPole g, m/s^2", AT(plant.cartpole.gravity))),
    cartpole(field("cartpole.cart_mass", T::kF32, "CartPole cart mass, kg", AT(plant.cartpole.cart_mass))),
    cartpole(field("cartpole.pole_mass", T::kF32, "CartPole pole mass, kg", AT(plant.cartpole.pole_mass))),
    cartpole(field("cartpole.half_length", T::kF32, "CartPole half the pole's length, m",
                   AT(plant.cartpole.half_length))),
    cartpole(field("cartpole.force", T::kF32, "CartPole push of either action, N", AT(plant.cartpole.force))),
    cartpole(field("cartpole.tau", T::kF32, "CartPole seconds per step", AT(plant.cartpole.tau))),
    cartpole(field("cartpole.semi_implicit", T::kBool, "CartPole semi-implicit Euler instead of explicit",
                   AT(plant.cartpole.semi_implicit))),
    cartpole(field("cartpole.x_threshold", T::kF32, "CartPole |x| that terminates, m", AT(plant.cartpole.x_threshold))),
    cartpole(field("cartpole.theta_threshold", T::kF32, "CartPole |theta| that terminates, rad (12 degrees)",
                   AT(plant.cartpole.theta_threshold))),
    cartpole(field("cartpole.init_range", T::kF32, "CartPole start state U(+-x) on all four",
                   AT(plant.cartpole.init_range))),
    cartpole(field("cartpole.horizon", T::kU32, "CartPole steps before truncation", AT(plant.cartpole.horizon))),
    cartpole(field("cartpole.probe_speed", T::kF32, "CartPole velocity range of the synthetic probe states",
                   AT(plant.cartpole.probe_speed))),
    mountain_car(field("mountaincar.min_position", T::kF32, "MountainCar left wall, m", AT(plant.mountain_car.min_position))),
    mountain_car(field("mountaincar.max_position", T::kF32, "MountainCar right end, m", AT(plant.mountain_car.max_position))),
    mountain_car(field("mountaincar.max_speed", T::kF32, "MountainCar speed limit, m per step", AT(plant.mountain_car.max_speed))),
    mountain_car(field("mountaincar.goal_position", T::kF32, "MountainCar position of the flag, m",
                       AT(plant.mountain_car.goal_position))),
    mountain_car(field("mountaincar.goal_velocity", T::kF32, "MountainCar speed the car must have at the flag",
                       AT(plant.mountain_car.goal_velocity))),
    mountain_car(field("mountaincar.force", T::kF32, "MountainCar push of actions 0 and 2", AT(plant.mountain_car.force))),
    mountain_car(field("mountaincar.gravity", T::kF32, "MountainCar pull of the slope, times cos(3 p)",
                       AT(plant.mountain_car.gravity))),
    mountain_car(field("mountaincar.init_low", T::kF32, "MountainCar start position's lower end, m",
                       AT(plant.mountain_car.init_low))),
    mountain_car(field("mountaincar.init_high", T::kF32, "MountainCar start position's upper end, m",
                       AT(plant.mountain_car.init_high))),
    mountain_car(field("mountaincar.horizon", T::kU32, "MountainCar steps before truncation", AT(plant.mountain_car.horizon))),
    acrobot(field("acrobot.dt", T::kF32, "Acrobot seconds per step (one RK4 step)", AT(plant.acrobot.dt))),
    acrobot(field("acrobot.link_length_1", T::kF32, "Acrobot l1, m", AT(plant.acrobot.link_length_1))),
    acrobot(field("acrobot.link_mass_1", T::kF32, "Acrobot m1, kg", AT(plant.acrobot.link_mass_1))),
    acrobot(field("acrobot.link_mass_2", T::kF32, "Acrobot m2, kg", AT(plant.acrobot.link_mass_2))),
    acrobot(field("acrobot.link_com_1", T::kF32, "Acrobot lc1, the first link's centre of mass, m",
                  AT(plant.acrobot.link_com_1))),
    acrobot(field("acrobot.link_com_2", T::kF32, "Acrobot lc2, m", AT(plant.acrobot.link_com_2))),
    acrobot(field("acrobot.link_moi", T::kF32, "Acrobot I1 = I2, kg m^2", AT(plant.acrobot.link_moi))),
    acrobot(field("acrobot.max_vel_1", T::kF32, "Acrobot dtheta1 limit, rad/s", AT(plant.acrobot.max_vel_1))),
    acrobot(field("acrobot.max_vel_2", T::kF32, "Acrobot dtheta2 limit, rad/s", AT(plant.acrobot.max_vel_2))),
    acrobot(field("acrobot.torque", T::kF32, "Acrobot torque of actions 0 and 2, N m", AT(plant.acrobot.torque))),
    acrobot(field("acrobot.gravity", T::kF32, "Acrobot g, m/s^2", AT(plant.acrobot.gravity))),
    acrobot(field("acrobot.nips", T::kBool, "Acrobot the NIPS dynamics instead of the book's", AT(plant.acrobot.nips))),
    acrobot(field("acrobot.init_range", T::kF32, "Acrobot start state U(+-x) on all four", AT(plant.acrobot.init_range))),
    acrobot(field("acrobot.horizon", T::kU32, "Acrobot steps before truncation", AT(plant.acrobot.horizon))),
    in_c(external(field("external.observations", T::kU32, "an external plant's observation size, 1..8",
                        AT(plant.external.observation_size))),
         C_AT(external_observations)),
    in_c(external(field("external.actions", T::kU32, "an external plant's action count, 2..8",
                        AT(plant.external.action_count))),
         C_AT(external_actions)),
    in_c(external(field("external.low", T::kObservationList,
                        "an external plant's observation box, lower ends (3.40282347e+38: unbounded)",
                        AT(plant.external.low))),
         C_AT(external_low)),
    in_c(external(field("external.high", T::kObservationList, "an external plant's observation box, upper ends",
                        AT(plant.external.high))),
         C_AT(external_high)),
    in_c(external(field("external.probe_low", T::kObservationList,
                        "an external plant's box of synthetic states (probes, distillation), lower ends",
                        AT(plant.external.probe_low))),
         C_AT(external_probe_low)),
    in_c(external(field("external.probe_high", T::kObservationList,
                        "an external plant's box of synthetic states, upper ends", AT(plant.external.probe_high))),
         C_AT(external_probe_high)),
    in_c(external(field("external.safe_action", T::kU32, "an external plant's action for a refused reading",
                        AT(plant.external.safe_action))),
         C_AT(external_safe_action)),
    in_c(external(field("external.reward_min", T::kF32, "an external plant's least reward per step",
                        AT(plant.external.reward_min))),
         C_AT(external_reward_min)),
    in_c(external(field("external.reward_max", T::kF32, "an external plant's largest reward per step",
                        AT(plant.external.reward_max))),
         C_AT(external_reward_max)),
    in_c(external(field("external.horizon", T::kU32, "an external plant's longest episode, steps",
                        AT(plant.external.horizon))),
         C_AT(external_horizon)),
    external(field("external.solved_return", T::kF32,
                   "an external plant's mean return that counts as solved, for the report (-3.40282347e+38: none)",
                   AT(plant.external.solved_return))),
    field("dqn.gamma", T::kF32, "discount, [0, 1]", AT(dqn.gamma)),
    in_c(field("dqn.batch_size", T::kU32, "minibatch, 1..4096", AT(dqn.batch_size)), C_AT(batch_size)),
    in_file(named(field("dqn.optimizer", T::kEnum, "the learner's step on the clipped gradients (race: sgd only)",
                        AT(dqn.optimizer)),
                  NAMES(DqnOptimizer, dqn_optimizer_name), kDqnOptimizerCount),
            FieldInFile::kIfNotDefault),
    in_c(field("dqn.replay_capacity", T::kU32, "replay ring size, 1..2^24", AT(dqn.replay_capacity)),
         C_AT(replay_capacity)),
    in_c(field("dqn.learning_starts", T::kU32, "updates start at this replay size", AT(dqn.learning_starts)),
         C_AT(learning_starts)),
    field("dqn.target_sync_steps", T::kU32, "target sync period in env steps", AT(dqn.target_sync_steps)),
    field("dqn.learning_rate", T::kF32, "alpha, the learner's step size", AT(dqn.learning_rate)),
    field("dqn.grad_clip", T::kF32, "C, element-wise", AT(dqn.grad_clip)),
    field("dqn.huber_delta", T::kF32, "Huber delta", AT(dqn.huber_delta)),
    field("dqn.epsilon_start", T::kF32, "epsilon-greedy start", AT(dqn.epsilon_start)),
    field("dqn.epsilon_decay", T::kF32, "per-episode factor", AT(dqn.epsilon_decay)),
    field("dqn.epsilon_min", T::kF32, "floor", AT(dqn.epsilon_min)),
    field("dqn.bootstrap_on_time_limit", T::kBool, "bootstrap through the time limit", AT(dqn.bootstrap_on_time_limit)),
    absent_means(field("dqn.finite_check_every", T::kU32,
                       "updates between scans of the parameters for NaN/Inf, >= 1 (also at every episode end)",
                       AT(dqn.finite_check_every)),
                 "1"),
    field("controller.epsilon_start", T::kF32, "eps_0", AT(controller.epsilon_start)),
    field("controller.epsilon_decay", T::kF32, "rho", AT(controller.epsilon_decay)),
    field("controller.epsilon_min", T::kF32, "eps_min", AT(controller.epsilon_min)),
    field("controller.temperature", T::kF32, "softmax tau", AT(controller.temperature)),
    field("controller.zscore_epsilon", T::kF32, "z-score eps", AT(controller.zscore_epsilon)),
    field("controller.top_k", T::kU32, "C_best size, 1..16", AT(controller.top_k)),
    named(field("controller.score_rule", T::kEnum, "a configuration's score from its evaluations",
                AT(controller.score_rule)),
          NAMES(ScoreRule, score_rule_name), kScoreRuleCount),
    named(field("transfer.mode", T::kEnum, "what a new network starts from on a switch (overlap: Algorithm 1)",
                AT(transfer.mode)),
          NAMES(TransferMode, transfer_mode_name), kTransferModeCount),
    field("transfer.distill_tolerance", T::kF32, "stop at this relative Q RMSE on the probes",
          AT(transfer.distill_tolerance)),
    field("transfer.distill_agreement", T::kF32, "and this greedy agreement on the probes",
          AT(transfer.distill_agreement)),
    field("transfer.distill_max_steps", T::kU32, "distillation step cap", AT(transfer.distill_max_steps)),
    field("transfer.distill_check_every", T::kU32, "steps between probe checks", AT(transfer.distill_check_every)),
    field("transfer.distill_learning_rate", T::kF32, "Adam step size", AT(transfer.distill_learning_rate)),
    field("transfer.distill_grad_clip", T::kF32, "element-wise gradient clip", AT(transfer.distill_grad_clip)),
    field("transfer.distill_box_fraction", T::kF32, "share of distillation states drawn from the probe box",
          AT(transfer.distill_box_fraction)),
    field("transfer.distill_advantage_weight", T::kF32, "weight of the advantage term of the distillation loss",
          AT(transfer.distill_advantage_weight)),
    field("transfer.guard", T::kBool, "refuse switches that stay above the drift bound", AT(transfer.guard)),
    field("transfer.guard_max_relative_drift", T::kF32, "the guard's bound on the relative Q RMSE",
          AT(transfer.guard_max_relative_drift)),
    view(field("space.layers", T::kSpaceLayers, "hidden layer counts", AT(space))),
    view(field("space.units", T::kSpaceUnits, "units per layer", AT(space))),
    view(field("space.activations", T::kSpaceActivations, "activations: relu, tanh, leaky_relu", AT(space))),
    for_agents(field("grow.ladder", T::kLadder, "grow's shapes, smallest first, each step exact", AT(grow.ladder)),
               kGrowOnly),
    for_agents(in_c(field("grow.interval", T::kU32, "episodes between grow's checks", AT(grow.interval_episodes)),
                    C_AT(grow_interval_episodes)),
               kGrowOnly),
    for_agents(in_c(field("grow.eval_episodes", T::kU32, "greedy episodes per check, 1..256", AT(grow.eval_episodes)),
                    C_AT(grow_eval_episodes)),
               kGrowOnly),
    for_agents(in_c(field("grow.patience", T::kU32, "checks without improvement that make a plateau, 0..16",
                          AT(grow.patience)),
                    C_AT(grow_patience)),
               kGrowOnly),
    for_agents(in_c(field("grow.plateau_tolerance", T::kF32,
                          "plateau/ceiling/helped tolerance, share of bound - random, [0, 1]",
                          AT(grow.plateau_tolerance)),
                    C_AT(grow_plateau_tolerance)),
               kGrowOnly),
    for_agents(in_c(field("grow.epsilon_on_growth", T::kF32, "epsilon-greedy raised to at least this on a growth",
                          AT(grow.epsilon_on_growth)),
                    C_AT(grow_epsilon_on_growth)),
               kGrowOnly),
    for_agents(in_c(field("grow.stop_when_unhelped", T::kBool, "stop growing once a growth did not help",
                          AT(grow.stop_when_unhelped)),
                    C_AT(grow_stop_when_unhelped)),
               kGrowOnly),
    for_agents(in_c(field("deploy.smallest_within", T::kF32,
                          "grow, race: deploy the smallest kept network (race: final candidate) within X% of the "
                          "best's gain over random, 0 = off",
                          AT(deploy.smallest_within)),
                    C_AT(deploy_smallest_within)),
               kKeepers),
    for_agents(in_c(field("deploy.best_evaluated", T::kBool,
                          "grow, race: deploy the best-evaluated kept network (race: final candidate)",
                          AT(deploy.best_evaluated)),
                    C_AT(deploy_best_evaluated)),
               kKeepers),
    for_agents(field("race.challengers", T::kU32, "K, challengers racing beside the incumbent, 0..4",
                     AT(race.challengers)),
               kRaceOnly),
    for_agents(field("race.interval", T::kU32, "episodes between the race's evaluations", AT(race.interval_episodes)),
               kRaceOnly),
    for_agents(field("race.eval_episodes", T::kU32, "greedy episodes per candidate and evaluation, 1..256",
                     AT(race.eval_episodes)),
               kRaceOnly),
    for_agents(named(field("race.nomination", T::kEnum,
                           "who nominates the challengers (the agent sets it: race learned, random-race uniform)",
                           AT(race.nomination)),
                     NAMES(RaceNomination, race_nomination_name), kRaceNominationCount),
               kRaceOnly),
    for_agents(named(field("race.restart", T::kEnum,
                           "a nominee starts from the incumbent by preserve+distill, or fresh", AT(race.restart)),
                     NAMES(RaceRestart, race_restart_name), kRaceRestartCount),
               kRaceOnly),
    for_agents(field("select.cost_weight", T::kF32,
                     "race: return given up per 1,000 multiply-accumulates per action in a candidate's score, >= 0",
                     AT(select.cost_weight)),
               kRaceOnly),
};

#undef AT
#undef NAMES
#undef C_AT

}  // namespace

const ConfigField* config_fields(std::size_t* count) {
  *count = sizeof kFields / sizeof kFields[0];
  return kFields;
}

std::uint64_t config_fields_fingerprint() {
  // FNV-1a over each stored field's name, a 0 and its type.
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&h](std::uint8_t byte) { h = (h ^ byte) * 1099511628211ull; };
  for (const ConfigField& f : kFields) {
    if (!f.stored) continue;
    for (const char* c = f.name; *c != '\0'; ++c) add(static_cast<std::uint8_t>(*c));
    add(0);
    add(static_cast<std::uint8_t>(f.type));
  }
  return h;
}

const ConfigField* config_field_find(const char* name) {
  if (name == nullptr) return nullptr;
  for (const ConfigField& f : kFields) {
    if (names_equal(f.name, name)) return &f;
  }
  return nullptr;
}

}  // namespace nasdqn
