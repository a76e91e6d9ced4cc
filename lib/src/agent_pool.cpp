// The agents that train one network at a time in the pool's two slots and
// pick the next by Algorithm 1's controller: nas (NAS-DQN, learned), random
// (Random-NAS) and fixed (a one-shape space). Their operations are the
// paper's: lines 1-4 at the start, one Double-DQN update per step, lines
// 21-30 at the end of an interval. grow reuses the pool's start, learning
// and checkpointed networks (pool_agent.h).
#include "agent_table.h"
#include "architecture_update.h"
#include "params_copy.h"
#include "pool_agent.h"

namespace nasdqn {
namespace pool_agent {

void start(Trainer& t) {
  // Algorithm 1, lines 1-4: sample c_current, build Q_w and Q_w- (the target
  // starts as a copy of the online network), empty interval.
  t.current = controller_sample(t.controller, t.controller_rng, nullptr);
  t.active_slot = 0;
  t.online = MlpView{t.space.configs[t.current], t.slot_params[0][0]};
  t.target = MlpView{t.space.configs[t.current], t.slot_params[0][1]};
  mlp_init(t.online, t.init_rng);
  copy_params(t.online.params, t.target.params, param_count(t.online.arch));
  adam_moments_reset(t.adam, param_count(t.online.arch));
}

DqnLearnResult learn(Trainer& t) {
  return dqn_update(t.config.dqn, t.online, t.target, t.replay, t.replay_rng, t.work, &t.adam);
}

void sync_targets(Trainer& t) { copy_params(t.online.params, t.target.params, param_count(t.online.arch)); }

bool params_finite(const Trainer& t) { return nasdqn::params_finite(t.online.params, param_count(t.online.arch)); }

std::size_t stored_params(const Trainer& t) {
  const std::size_t previous = t.deploy_previous ? param_count(t.space.configs[t.previous_index]) : 0u;
  return 2u * param_count(t.space.configs[t.current]) + previous;
}

void write_params(const Trainer& t, ByteWriter& w) {
  const std::size_t n = param_count(t.online.arch);
  for (std::size_t k = 0; k < n; ++k) w.f32(t.online.params[k]);
  for (std::size_t k = 0; k < n; ++k) w.f32(t.target.params[k]);
  // The network a finished run deploys (trainer_trained_network).
  if (t.deploy_previous) {
    const MlpView previous = deployed(t);
    const std::size_t m = param_count(previous.arch);
    for (std::size_t k = 0; k < m; ++k) w.f32(previous.params[k]);
  }
}

void read_params(Trainer& t, const ArchConfig& arch, ByteReader& r) {
  // The online network goes to pool slot 0; a finished run's deployed
  // network to the idle slot, where the trainer left it.
  t.active_slot = 0;
  t.online = MlpView{arch, t.slot_params[0][0]};
  t.target = MlpView{arch, t.slot_params[0][1]};
  const std::size_t n = param_count(arch);
  for (std::size_t k = 0; k < n; ++k) t.online.params[k] = r.f32();
  for (std::size_t k = 0; k < n; ++k) t.target.params[k] = r.f32();
  const std::size_t previous = t.deploy_previous ? param_count(t.space.configs[t.previous_index]) : 0u;
  for (std::size_t k = 0; k < previous; ++k) t.slot_params[1][0][k] = r.f32();
}

MlpView deployed(const Trainer& t) {
  if (!t.deploy_previous) return t.online;
  return MlpView{t.space.configs[t.previous_index], t.slot_params[1u - t.active_slot][0]};
}

std::size_t capacity_params(const TrainerConfig&, std::size_t max_params) {
  return 3u * max_params;  // online, target and a finished run's deployed network
}

namespace {

Status validate_search(const TrainerConfig& c) { return search_space_validate(c.space); }
Status validate_fixed(const TrainerConfig& c) { return arch_validate(c.fixed_arch); }

SearchSpace shapes_searched(const TrainerConfig& c) { return c.space; }
SearchSpace shapes_fixed(const TrainerConfig& c) {
  SearchSpace s{};
  s.configs[0] = c.fixed_arch;
  s.size = 1;
  return s;
}

ControllerKind controller_learned(const TrainerConfig&) { return ControllerKind::kLearned; }
ControllerKind controller_uniform(const TrainerConfig&) { return ControllerKind::kRandom; }
ControllerKind controller_fixed(const TrainerConfig&) { return ControllerKind::kFixed; }

std::uint32_t interval_m(const TrainerConfig& c) { return c.interval_episodes; }

// Adam's moments for a switch that distils (a one-shape space never
// switches).
bool carves_distill_moments_on_switch(const TrainerConfig& c, const SearchSpace& space) {
  return transfer_distills(c.transfer.mode) && space.size > 1u;
}

void carve_nothing(const TrainerConfig&, const SearchSpace&, std::size_t, Arena&, GrowState&, RaceState&,
                   TrainerFootprint&) {}

bool update_scored(Trainer& t, DecisionRecord& rec) { return search_update(t, rec, true); }
bool update_unscored(Trainer& t, DecisionRecord& rec) { return search_update(t, rec, false); }

}  // namespace

std::uint32_t candidate_count_none(const Trainer&) { return 0; }
TrainerCandidate candidate_none(const Trainer&, std::uint32_t) { return TrainerCandidate{}; }
float random_return_none(const Trainer&) { return 0.0f; }
void write_state_none(const Trainer&, ByteWriter&) {}
void read_state_none(Trainer&, ByteReader&) {}
const char* check_state_none(const Trainer&) { return nullptr; }

}  // namespace pool_agent

// The operations the three agents share; the four they differ in are
// named.
#define NASDQN_POOL_AGENT(VALIDATE, SHAPES, CONTROLLER, UPDATE)                                              \
  AgentOps {                                                                                                 \
    pool_agent::VALIDATE, pool_agent::SHAPES, pool_agent::CONTROLLER, pool_agent::interval_m, false, true,  \
        pool_agent::carves_distill_moments_on_switch, pool_agent::carve_nothing, pool_agent::start,         \
        pool_agent::learn, pool_agent::sync_targets, pool_agent::params_finite, pool_agent::UPDATE,         \
        pool_agent::deployed, pool_agent::candidate_count_none, pool_agent::candidate_none,                 \
        pool_agent::random_return_none                                                                      \
  }

// nas: the learned controller scores every interval (line 21).
extern const AgentOps kNasOps = NASDQN_POOL_AGENT(validate_search, shapes_searched, controller_learned, update_scored);
// random: draws uniformly and skips UpdateScore.
extern const AgentOps kRandomOps =
    NASDQN_POOL_AGENT(validate_search, shapes_searched, controller_uniform, update_unscored);
// fixed: its one shape; the controller can only draw it again.
extern const AgentOps kFixedOps = NASDQN_POOL_AGENT(validate_fixed, shapes_fixed, controller_fixed, update_scored);

#undef NASDQN_POOL_AGENT

// Their networks: online, target and a finished run's deployed one; no
// state of their own.
extern const AgentCheckpointOps kPoolCheckpointOps = {
    pool_agent::write_state_none, pool_agent::read_state_none, pool_agent::check_state_none,
    pool_agent::stored_params,    pool_agent::write_params,    pool_agent::read_params,
    pool_agent::capacity_params,
};

}  // namespace nasdqn
