#include "nasdqn/trainer.h"

#include <new>

#include "agent_table.h"
#include "architecture_update.h"
#include "arena.h"
#include "checks.h"
#include "dassert.h"
#include "epsilon.h"
#include "params_copy.h"
#include "sink_notify.h"

namespace nasdqn {
namespace {

}  // namespace

SearchSpace trainer_space(const TrainerConfig& cfg) {
  SearchSpace s = agent_ops(cfg.agent).shapes(cfg);
  const PlantSpec plant = plant_spec(cfg.plant);
  for (std::uint16_t k = 0; k < s.size; ++k) {
    s.configs[k] = arch_for_sizes(s.configs[k], plant.observation_size, plant.action_count);
  }
  return s;
}

namespace {

// The Trainer members that point into the storage block, under the same
// names: measuring a footprint carves into this (a few hundred bytes of
// stack), not into a whole scratch Trainer (2.9 KiB on the Cortex-M4F, once
// its deepest stack path).
struct CarvedPointers {
  float* slot_params[2][2] = {};
  DqnWorkspace work;
  ReplayBuffer replay;
  float* probe_x = nullptr;
  float* probe_q_old = nullptr;
  float* probe_q_new = nullptr;
  float* probe_scratch_a = nullptr;
  float* probe_scratch_b = nullptr;
  float* distill_m = nullptr;
  float* distill_v = nullptr;
  AdamMoments adam;
  union {  // as the Trainer's: the agent's carve constructs its own
    GrowState grow;
    RaceState race;
  };
  CarvedPointers() : grow() {}
};

// Carves the block (or measures it when arena.base is null) into `t`, a
// Trainer or CarvedPointers; in the measuring pass every pointer is null and
// never used.
template <typename Pointers>
void carve(const TrainerConfig& cfg, const SearchSpace& space, Arena& arena, Pointers& t,
           TrainerFootprint& fp) {
  const std::size_t max_params = max_param_count(space);
  const std::size_t layers = max_layers(space);
  const std::size_t width = max_units(space);
  const std::size_t batch = cfg.dqn.batch_size;
  const std::size_t probes = cfg.probe_states;
  const PlantSpec plant = plant_spec(cfg.plant);
  const std::size_t inputs = plant.observation_size;
  const std::size_t outputs = plant.action_count;
  fp.max_params = max_params;

  const AgentOps& agent = agent_ops(cfg.agent);
  std::size_t mark = arena.used;
  for (int slot = 0; slot < 2 && agent.uses_pool; ++slot) {
    for (int role = 0; role < 2; ++role) t.slot_params[slot][role] = arena_take<float>(arena, max_params);
  }
  fp.networks = arena.used - mark;

  mark = arena.used;
  t.work.grads = arena_take<float>(arena, max_params);
  t.work.transpose = arena_take<float>(arena, max_layer_weights(space));
  fp.gradients = arena.used - mark;

  mark = arena.used;
  DqnWorkspace& w = t.work;
  w.states = arena_take<float>(arena, batch * inputs);
  w.next_states = arena_take<float>(arena, batch * inputs);
  w.rewards = arena_take<float>(arena, batch);
  w.actions = arena_take<std::uint8_t>(arena, batch);
  w.dones = arena_take<std::uint8_t>(arena, batch);
  for (std::size_t l = 0; l < layers; ++l) w.hidden[l] = arena_take<float>(arena, batch * width);
  w.scratch_a = arena_take<float>(arena, batch * width);
  w.scratch_b = arena_take<float>(arena, batch * width);
  w.q = arena_take<float>(arena, batch * outputs);
  w.q_next_online = arena_take<float>(arena, batch * outputs);
  w.q_next_target = arena_take<float>(arena, batch * outputs);
  w.dq = arena_take<float>(arena, batch * outputs);
  fp.activations = arena.used - mark;

  mark = arena.used;
  t.replay.words = arena_take<float>(arena, cfg.dqn.replay_capacity * replay_slot_words(plant.observation_size));
  fp.replay = arena.used - mark;

  mark = arena.used;
  t.probe_x = arena_take<float>(arena, probes * inputs);
  t.probe_q_old = arena_take<float>(arena, probes * outputs);
  t.probe_q_new = arena_take<float>(arena, probes * outputs);
  t.probe_scratch_a = arena_take<float>(arena, probes * width);
  t.probe_scratch_b = arena_take<float>(arena, probes * width);
  fp.probes = arena.used - mark;

  mark = arena.used;
  if (agent.carves_distill_moments(cfg, space)) {
    t.distill_m = arena_take<float>(arena, max_params);
    t.distill_v = arena_take<float>(arena, max_params);
  }
  fp.distillation = arena.used - mark;

  mark = arena.used;
  if (cfg.dqn.optimizer == DqnOptimizer::kAdam) {
    t.adam.m = arena_take<float>(arena, max_params);
    t.adam.v = arena_take<float>(arena, max_params);
  }
  fp.optimizer = arena.used - mark;

  // The agent's own: grow's kept networks, the race's candidates.
  agent.carve(cfg, space, plant.state_size, arena, t.grow, t.race, fp);

  fp.total = arena.used;
}

// Line 6 for the built-in plant: s_0 from the trainer's own pendulum.
void reset_plant(Trainer& t) {
  t.plant = plant_reset(t.config.plant, t.env_rng);
  plant_observe(t.config.plant, t.plant, t.observation);
}

// Line 7: G = 0 (and the episode's diagnostics) when an episode starts.
void start_episode(Trainer& t) {
  t.episode_return = 0.0f;
  t.episode_updates = 0;
  t.episode_loss_sum = 0.0f;
}

// The learning networks' parameters: the acting one, and every race
// candidate.
bool learning_params_finite(const Trainer& t) { return agent_ops(t.config.agent).params_finite(t); }

void mark_diverged(Trainer& t, DivergenceKind kind) {
  t.divergence.kind = kind;
  t.divergence.episode = t.episodes_done + 1u;
  t.divergence.episode_step = t.episode_step;
  t.divergence.total_step = t.total_steps;
}

// Line 9: act epsilon-greedily on Q_w(s_t, .); the action waits for its
// tell.
std::uint32_t act(Trainer& t, const float* observation) {
  if (t.episode_step == 0u) start_episode(t);
  if (observation != t.observation) {
    for (std::uint32_t d = 0; d < t.replay.observation_size; ++d) t.observation[d] = observation[d];
  }
  const std::uint32_t action = dqn_select_action(t.online, t.observation, t.epsilon, t.explore_rng,
                                                 t.work.scratch_a, t.work.scratch_b, t.work.q);
  t.pending_action = static_cast<std::uint8_t>(action);
  t.awaiting_tell = true;
  return action;
}

// Lines 11-14: store the transition (with how its episode went on), then
// one Double-DQN minibatch update once D holds learning_starts, and the
// periodic target sync.
void store_and_learn(Trainer& t, float reward, const float* next_observation, bool terminated,
                     bool truncated) {
  const TrainerConfig& cfg = t.config;
  const std::uint32_t n = t.replay.observation_size;
  Transition tr;
  for (std::uint32_t d = 0; d < n; ++d) {
    tr.state[d] = t.observation[d];
    tr.next_state[d] = next_observation[d];
  }
  tr.reward = reward;
  tr.action = t.pending_action;
  tr.end = terminated ? TransitionEnd::kTerminated : (truncated ? TransitionEnd::kTruncated : TransitionEnd::kContinues);
  replay_push(t.replay, tr);
  t.awaiting_tell = false;
  for (std::uint32_t d = 0; d < n; ++d) t.observation[d] = next_observation[d];
  t.episode_return = t.episode_return + reward;
  t.episode_step += 1u;
  t.total_steps += 1u;
  const AgentOps& agent = agent_ops(cfg.agent);
  if (t.replay.size >= cfg.dqn.learning_starts) {
    // One minibatch; in a race every candidate learns on it.
    const DqnLearnResult learned = agent.learn(t);
    t.total_updates += 1u;
    t.episode_updates += 1u;
    t.episode_loss_sum = t.episode_loss_sum + learned.mean_loss;
    if (!learned.td_finite) {
      mark_diverged(t, DivergenceKind::kTdError);
    } else if (t.total_updates % cfg.dqn.finite_check_every == 0u && !learning_params_finite(t)) {
      mark_diverged(t, DivergenceKind::kParameters);
    }
  }
  if (t.total_steps % cfg.dqn.target_sync_steps == 0u) agent.sync_targets(t);
}

// Lines 15-17: report the episode, decay epsilon-greedy's epsilon (once per
// episode), add G to R_interval, ep_interval += 1.
void end_episode(Trainer& t, const TrainerSink* sink) {
  t.episodes_done += 1u;
  EpisodeRecord er;
  er.episode = t.episodes_done;
  er.episode_return = t.episode_return;
  er.arch_index = t.current;
  er.arch = trainer_current_arch(t);
  er.steps = t.episode_step;
  er.updates = t.episode_updates;
  er.epsilon = t.epsilon;
  er.mean_loss = t.episode_updates == 0u ? 0.0f : t.episode_loss_sum / static_cast<float>(t.episode_updates);
  notify_episode(sink, er);
  t.epsilon = decay_epsilon(t.epsilon, t.config.dqn.epsilon_decay, t.config.dqn.epsilon_min);
  t.episode_step = 0;
  t.interval_return_sum = t.interval_return_sum + t.episode_return;
  t.interval_episodes += 1u;
}

// Line 18: ep_interval = M. After the final episode with
// final_architecture_update = false the interval closes without an update.
// grow checks every grow.interval_episodes and always after the final
// episode, so that the network a run ends with is evaluated and kept; the
// race likewise, so that its deployed incumbent won the final evaluation.
bool interval_complete(Trainer& t) {
  if (agent_ops(t.config.agent).updates_after_final_episode) {
    return t.interval_episodes >= trainer_interval_episodes(t.config) || trainer_finished(t);
  }
  if (t.interval_episodes < t.config.interval_episodes) return false;
  if (!t.config.final_architecture_update && trainer_finished(t)) {
    t.interval_return_sum = 0.0f;
    t.interval_episodes = 0;
    return false;
  }
  return true;
}

}  // namespace

std::uint32_t trainer_interval_episodes(const TrainerConfig& c) { return agent_ops(c.agent).interval(c); }

Status trainer_config_validate(const TrainerConfig& c) {
  if (static_cast<int>(c.agent) >= kAgentKindCount) {
    return make_error(StatusCode::kInvalidArgument, "agent must be nas, random, fixed, grow or race");
  }
  NASDQN_RETURN_IF_ERROR(agent_ops(c.agent).validate(c));
  if (c.total_episodes < 1u) {
    return make_error(StatusCode::kInvalidArgument, "total_episodes must be >= 1");
  }
  if (c.interval_episodes < 1u) {
    return make_error(StatusCode::kInvalidArgument, "interval_episodes (M) must be >= 1");
  }
  NASDQN_RETURN_IF_ERROR(check_in_range(c.prune_keep_fraction, 0.0f, 1.0f,
                                        "prune_keep_fraction must be finite and in [0, 1]"));
  if (c.probe_states < 1u || c.probe_states > kMaxProbeStates) {
    return make_error(StatusCode::kInvalidArgument, "probe_states must be in 1..1024");
  }
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.probe_theta, "probe_theta must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.probe_omega, "probe_omega must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(plant_validate(c.plant));
  NASDQN_RETURN_IF_ERROR(dqn_validate(c.dqn));
  NASDQN_RETURN_IF_ERROR(controller_config_validate(c.controller));
  NASDQN_RETURN_IF_ERROR(transfer_config_validate(c.transfer));
  // Validated for every agent, so that a bad value is refused wherever it is
  // given, though only grow reads them.
  NASDQN_RETURN_IF_ERROR(grow_config_validate(c.grow));
  NASDQN_RETURN_IF_ERROR(deploy_config_validate(c.deploy));
  NASDQN_RETURN_IF_ERROR(race_config_validate(c.race));
  NASDQN_RETURN_IF_ERROR(select_config_validate(c.select));
  return ok_status();
}

Status trainer_footprint(const TrainerConfig& config, TrainerFootprint* out) {
  NASDQN_RETURN_IF_ERROR(trainer_config_validate(config));
  Arena measure;
  CarvedPointers unused;  // receives null pointers only
  TrainerFootprint fp;
  carve(config, trainer_space(config), measure, unused, fp);
  *out = fp;
  return ok_status();
}

Status trainer_storage_bytes(const TrainerConfig& config, std::size_t* bytes) {
  TrainerFootprint fp;
  NASDQN_RETURN_IF_ERROR(trainer_footprint(config, &fp));
  *bytes = fp.total;
  return ok_status();
}

Status trainer_init(Trainer* t, const TrainerConfig& config, void* storage, std::size_t storage_bytes) {
  TrainerFootprint fp;
  NASDQN_RETURN_IF_ERROR(trainer_footprint(config, &fp));
  if (storage == nullptr) {
    return make_error(StatusCode::kInvalidArgument, "trainer storage is null");
  }
  if (reinterpret_cast<std::uintptr_t>(storage) % kStorageAlignment != 0u) {
    return make_error(StatusCode::kInvalidArgument, "trainer storage must be 64-byte aligned");
  }
  if (storage_bytes < fp.total) {
    return make_error(StatusCode::kBufferTooSmall,
                      "trainer storage is smaller than trainer_storage_bytes() reports");
  }

  // Constructed in place: `*t = Trainer{}` builds a temporary Trainer on
  // the stack first (2.7 KiB of the Cortex-M4F's worst-case stack).
  ::new (static_cast<void*>(t)) Trainer();
  t->config = config;
  t->space = trainer_space(config);
  Arena arena;
  arena.base = static_cast<std::uint8_t*>(storage);
  arena.capacity = storage_bytes;
  carve(config, t->space, arena, *t, t->footprint);
  // The block is carved exactly as the footprint measured it, within it.
  NASDQN_DASSERT(arena.used == fp.total && arena.used <= storage_bytes);
  const PlantSpec plant = plant_spec(config.plant);
  float* slots = t->replay.words;
  NASDQN_RETURN_IF_ERROR(replay_init(&t->replay, slots, config.dqn.replay_capacity, plant.observation_size));

  t->env_rng = rng_for_stream(config.seed, RngStream::kEnvironment);
  t->explore_rng = rng_for_stream(config.seed, RngStream::kExploration);
  t->replay_rng = rng_for_stream(config.seed, RngStream::kReplay);
  t->init_rng = rng_for_stream(config.seed, RngStream::kWeightInit);
  t->controller_rng = rng_for_stream(config.seed, RngStream::kController);
  t->distill_rng = rng_for_stream(config.seed, RngStream::kDistill);
  Rng probe_rng = rng_for_stream(config.seed, RngStream::kProbe);
  const ProbeBox box{config.probe_theta, config.probe_omega};
  for (std::uint32_t p = 0; p < config.probe_states; ++p) {
    plant_synthetic_observation(config.plant, box, probe_rng, t->probe_x + p * plant.observation_size);
  }

  NASDQN_RETURN_IF_ERROR(controller_init(&t->controller, agent_ops(config.agent).controller(config),
                                         config.controller, t->space.size, 0));

  t->epsilon = config.dqn.epsilon_start;
  agent_ops(config.agent).start(*t);  // Algorithm 1's lines 1-4, or the agent's own start
  return ok_status();
}

bool trainer_finished(const Trainer& t) { return t.episodes_done >= t.config.total_episodes; }

namespace {
// Lines 11-31 once the plant has answered the pending action.
StepEvents tell(Trainer& t, float reward, const float* next_observation, bool terminated, bool truncated,
                const TrainerSink* sink) {
  StepEvents events;
  store_and_learn(t, reward, next_observation, terminated, truncated);  // lines 11-14
  if (trainer_diverged(t)) {
    events.diverged = true;
    return events;
  }
  if (!terminated && !truncated) return events;
  events.episode_ended = true;
  end_episode(t, sink);                            // lines 15-17
  // The scan at every episode end, whatever dqn.finite_check_every says
  // (the network may also be a freshly transferred one after a switch).
  if (!learning_params_finite(t)) {
    mark_diverged(t, DivergenceKind::kParameters);
    t.divergence.episode = t.episodes_done;
    events.diverged = true;
    return events;
  }
  if (!interval_complete(t)) return events;        // line 18
  events.architecture_updated = true;
  events.switched = update_architecture(t, sink);  // lines 19-31
  return events;
}

bool values_finite(const float* v, std::uint32_t n) {
  for (std::uint32_t k = 0; k < n; ++k) {
    if (!is_finite(v[k])) return false;
  }
  return true;
}

// What refuses an act or a tell before anything changes.
Status check_running(const Trainer& t) {
  if (t.online.params == nullptr) {
    return make_error(StatusCode::kFailedPrecondition, "trainer is not initialised (call trainer_init first)");
  }
  if (trainer_diverged(t)) {
    return make_error(StatusCode::kFailedPrecondition, "the trainer diverged (a non-finite value); it acts no more");
  }
  if (trainer_finished(t)) {
    return make_error(StatusCode::kFailedPrecondition, "the run has done all its episodes");
  }
  return ok_status();
}

Status check_observation(const Trainer& t, const float* observation, std::uint32_t size) {
  if (observation == nullptr) return make_error(StatusCode::kInvalidArgument, "observation is null");
  if (size != t.replay.observation_size) {
    return make_error(StatusCode::kInvalidArgument, "observation size is not the plant's observation size");
  }
  if (!values_finite(observation, size)) {
    return make_error(StatusCode::kNonFinite, "observation holds a NaN or Inf");
  }
  return ok_status();
}
}  // namespace

Status trainer_act(Trainer& t, const float* observation, std::uint32_t observation_size, std::uint32_t* action) {
  if (action == nullptr) return make_error(StatusCode::kInvalidArgument, "action is null");
  NASDQN_RETURN_IF_ERROR(check_running(t));
  if (t.awaiting_tell) {
    return make_error(StatusCode::kFailedPrecondition, "trainer_act called twice: the last action awaits its trainer_tell");
  }
  NASDQN_RETURN_IF_ERROR(check_observation(t, observation, observation_size));
  *action = act(t, observation);
  return ok_status();
}

Status trainer_tell(Trainer& t, float reward, const float* next_observation, std::uint32_t observation_size,
                    bool terminated, bool truncated, const TrainerSink* sink, StepEvents* events) {
  if (events != nullptr) *events = StepEvents{};
  NASDQN_RETURN_IF_ERROR(check_running(t));
  if (!t.awaiting_tell) {
    return make_error(StatusCode::kFailedPrecondition, "trainer_tell without a trainer_act: no action awaits its result");
  }
  NASDQN_RETURN_IF_ERROR(check_observation(t, next_observation, observation_size));
  if (!is_finite(reward)) return make_error(StatusCode::kNonFinite, "reward is a NaN or Inf");
  const StepEvents happened = tell(t, reward, next_observation, terminated, truncated, sink);
  if (events != nullptr) *events = happened;
  return ok_status();
}

StepEvents trainer_step(Trainer& t, const TrainerSink* sink) {
  if (trainer_finished(t) || trainer_diverged(t) || t.awaiting_tell) return StepEvents{};
  if (!plant_simulated(t.config.plant)) return StepEvents{};  // the caller steps it: act and tell
  if (t.episode_step == 0u) reset_plant(t);                               // line 6
  const std::uint32_t action = act(t, t.observation);                     // lines 7-9
  const PlantStep out = plant_step(t.config.plant, &t.plant, action);    // line 10
  return tell(t, out.reward, out.observation, out.terminated, out.truncated, sink);  // lines 11-31
}

void trainer_run_episode(Trainer& t, const TrainerSink* sink) {
  if (trainer_finished(t) || trainer_diverged(t)) return;
  if (t.awaiting_tell || !plant_simulated(t.config.plant)) return;
  do {
    trainer_step(t, sink);
  } while (t.episode_step != 0u && !trainer_diverged(t));
}

void trainer_run(Trainer& t, const TrainerSink* sink) {
  if (t.awaiting_tell || !plant_simulated(t.config.plant)) return;
  while (!trainer_finished(t) && !trainer_diverged(t)) trainer_step(t, sink);
}

const char* divergence_kind_text(DivergenceKind kind) {
  switch (kind) {
    case DivergenceKind::kNone: return "none";
    case DivergenceKind::kTdError: return "the TD error";
    case DivergenceKind::kParameters: return "the network's parameters";
  }
  return "none";  // GCOVR_EXCL_LINE: the switch covers every kind
}

MlpView trainer_trained_network(const Trainer& t) { return agent_ops(t.config.agent).deployed(t); }

std::uint32_t trainer_candidate_count(const Trainer& t) {
  if (t.online.params == nullptr) return 0;
  return agent_ops(t.config.agent).candidate_count(t);
}

TrainerCandidate trainer_candidate(const Trainer& t, std::uint32_t k) {
  if (t.online.params == nullptr) return TrainerCandidate{};
  return agent_ops(t.config.agent).candidate(t, k);  // an empty one beyond the count
}

float trainer_random_return(const Trainer& t) {
  if (t.online.params == nullptr) return 0.0f;
  return agent_ops(t.config.agent).random_return(t);
}

void trainer_q_values(Trainer& t, const float* observation, float* q_out) {
  mlp_forward(t.online, observation, 1, t.work.scratch_a, t.work.scratch_b, q_out);
}

}  // namespace nasdqn
