#include "nasdqn/golden.h"

#include "golden_run.h"
#include "nasdqn/agents.h"
#include "nasdqn/hash.h"

namespace nasdqn {

const char* golden_agent_name(std::uint32_t agent_index) {
  std::size_t count = 0;
  const AgentPreset* presets = agent_presets(&count);
  return agent_index < kGoldenAgentCount ? presets[agent_index].name : "unknown";
}

void apply_golden_agent(TrainerConfig& c, std::uint32_t agent_index, const FixedShapes& shapes) {
  std::size_t count = 0;
  const AgentPreset* presets = agent_presets(&count);
  static_assert(kGoldenAgentCount <= 10, "the golden agents are the first presets");
  const int large = agent_preset_index("large");
  agent_preset_apply(presets[agent_index < kGoldenAgentCount ? agent_index : static_cast<std::uint32_t>(large)],
                     shapes, c);
  // Each setting below is read only by the agents it names, so it is set
  // for all of them.
  // nas-fp's switches and the race's nominees distil for at most 40 steps.
  c.transfer.distill_max_steps = 40;
  c.transfer.distill_check_every = 10;
  // grow: three rungs, a check every 3 episodes on 4 start states, and
  // every check a plateau (patience 0, tolerance 0), so the run grows 2x32
  // -> 2x64 at episode 3 and asks whether that helped at episode 6.
  const ArchConfig& small = shapes.small;
  ArchLadder ladder{};
  ladder.rungs[0] = small;
  ladder.rungs[1] = ArchConfig{small.layers, static_cast<std::uint16_t>(2u * small.units), small.activation};
  ladder.rungs[2] = ArchConfig{static_cast<std::uint16_t>(small.layers + 1u),
                               static_cast<std::uint16_t>(2u * small.units), small.activation};
  ladder.size = 3;
  c.grow.ladder = ladder;
  c.grow.interval_episodes = 3;
  c.grow.eval_episodes = 4;
  c.grow.patience = 0;
  c.grow.plateau_tolerance = 0.0f;
  c.grow.stop_when_unhelped = false;
  // race and random-race: two challengers beside the incumbent, an
  // evaluation every 3 episodes on 4 start states, nominees distilled from
  // the incumbent: two rounds of nominations and a final evaluation within
  // the 9 episodes.
  c.race.challengers = 2;
  c.race.interval_episodes = 3;
  c.race.eval_episodes = 4;
  c.race.restart = RaceRestart::kDistill;
}

void apply_golden_schedule(TrainerConfig& c) {
  // Seed 3 makes the learned controller both explore and exploit (two
  // softmax decisions) and switch three times in its three updates.
  c.seed = 3;
  c.total_episodes = kGoldenEpisodes;
  c.interval_episodes = 3;
  c.plant.pendulum.horizon = 40;
  c.dqn.learning_starts = 50;
  c.dqn.target_sync_steps = 25;
  c.dqn.epsilon_decay = 0.9f;
  // A faster controller schedule so the learned controller also takes
  // softmax (non-exploring) decisions within three updates.
  c.controller.epsilon_decay = 0.5f;
  c.controller.epsilon_min = 0.1f;
}

TrainerConfig golden_config(std::uint32_t agent_index, PlantKind plant) {
  TrainerConfig c;
  c.plant.kind = plant;
  if (plant == PlantKind::kCartPole) c.plant.cartpole.horizon = 40;
  apply_golden_agent(c, agent_index, FixedShapes{});
  apply_golden_schedule(c);
  c.probe_states = 16;
  c.dqn.batch_size = 8;
  c.dqn.replay_capacity = 400;  // wraps: 9 episodes x 40 steps = 360 pushes, pruned twice
  return c;
}

std::size_t golden_storage_bytes() {
  std::size_t most = 0;
  for (int p = 0; p < kSimulatedPlantCount; ++p) {
    for (std::uint32_t a = 0; a < kGoldenAgentCount; ++a) {
      std::size_t bytes = 0;
      if (trainer_storage_bytes(golden_config(a, static_cast<PlantKind>(p)), &bytes).ok() && bytes > most) {
        most = bytes;
      }
    }
  }
  return most;
}

namespace {
struct GoldenSink {
  GoldenAgentResult* result;
  Hasher episodes;
  Hasher decisions;
};

void on_episode(void* context, const EpisodeRecord& r) {
  GoldenSink& s = *static_cast<GoldenSink*>(context);
  if (r.episode >= 1u && r.episode <= kGoldenEpisodes) {
    s.result->returns[r.episode - 1u] = r.episode_return;
    s.result->arch_per_episode[r.episode - 1u] = r.arch_index;
  }
  hash_episode(s.episodes, r);
}

void on_decision(void* context, const DecisionRecord& r) {
  GoldenSink& s = *static_cast<GoldenSink*>(context);
  s.result->decisions += 1u;
  if (r.switched) s.result->switches += 1u;
  hash_decision(s.decisions, r);
}

// The caller's side of act / tell: the built-in plant as an integrator's
// plant, reset from its own copy of the environment stream.
Status run_act_tell(Trainer& trainer, const TrainerSink* sink) {
  const PlantConfig& plant = trainer.config.plant;
  const std::uint32_t size = plant_spec(plant).observation_size;
  Rng env_rng = rng_for_stream(trainer.config.seed, RngStream::kEnvironment);
  PlantState state;
  float observation[kMaxObservationSize] = {};
  bool in_episode = false;
  while (!trainer_finished(trainer) && !trainer_diverged(trainer)) {
    if (!in_episode) {
      state = plant_reset(plant, env_rng);
      plant_observe(plant, state, observation);
      in_episode = true;
    }
    std::uint32_t action = 0;
    NASDQN_RETURN_IF_ERROR(trainer_act(trainer, observation, size, &action));
    const PlantStep out = plant_step(plant, &state, action);
    StepEvents events;
    NASDQN_RETURN_IF_ERROR(
        trainer_tell(trainer, out.reward, out.observation, size, out.terminated, out.truncated, sink, &events));
    for (std::uint32_t d = 0; d < size; ++d) observation[d] = out.observation[d];
    if (events.episode_ended) in_episode = false;
  }
  return ok_status();
}
}  // namespace

Status golden_run_config(const TrainerConfig& config, void* storage, std::size_t storage_bytes,
                         GoldenAgentResult* out, GoldenDriver driver) {
  Trainer trainer;
  NASDQN_RETURN_IF_ERROR(trainer_init(&trainer, config, storage, storage_bytes));
  *out = GoldenAgentResult{};
  GoldenSink gs{out, Hasher{}, Hasher{}};
  TrainerSink sink;
  sink.context = &gs;
  sink.on_episode = on_episode;
  sink.on_decision = on_decision;
  if (driver == GoldenDriver::kActTell) {
    NASDQN_RETURN_IF_ERROR(run_act_tell(trainer, &sink));
  } else {
    trainer_run(trainer, &sink);
  }

  Hasher weights;
  hash_mlp(weights, trainer.online);
  hash_mlp(weights, trainer.target);
  out->episodes_hash = gs.episodes.state;
  out->decisions_hash = gs.decisions.state;
  out->weights_hash = weights.state;
  Hasher all;
  hash_u64(all, out->episodes_hash);
  hash_u64(all, out->decisions_hash);
  hash_u64(all, out->weights_hash);
  out->hash = all.state;
  return ok_status();
}

Status golden_run_agent(std::uint32_t agent_index, void* storage, std::size_t storage_bytes,
                        GoldenAgentResult* out, GoldenDriver driver, PlantKind plant) {
  if (agent_index >= kGoldenAgentCount) {
    return make_error(StatusCode::kInvalidArgument, "golden agent index must be 0..8");
  }
  if (static_cast<int>(plant) >= kSimulatedPlantCount) {
    return make_error(StatusCode::kInvalidArgument, "golden plant must be a built-in plant");
  }
  return golden_run_config(golden_config(agent_index, plant), storage, storage_bytes, out, driver);
}

std::uint64_t golden_combined_hash(const GoldenAgentResult* results, std::uint32_t count) {
  Hasher h;
  for (std::uint32_t k = 0; k < count; ++k) hash_u64(h, results[k].hash);
  return h.state;
}

}  // namespace nasdqn
