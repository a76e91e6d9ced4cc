#include "hil_loop.h"

#include "hil_rig.h"
#include "nasdqn/hash.h"

namespace hil {

int example_config(nasdqn_trainer_config* c) {
  const int s = nasdqn_trainer_config_mcu(c, NASDQN_AGENT_NAS);
  if (s != NASDQN_OK) return s;
  c->seed = 3;
  c->total_episodes = kEpisodes;
  c->interval_episodes = 3;
  c->plant = NASDQN_PLANT_EXTERNAL;
  c->external_observations = kObservations;
  c->external_actions = kActions;
  for (std::uint32_t d = 0; d < NASDQN_MAX_OBSERVATIONS; ++d) {
    c->external_low[d] = c->external_high[d] = c->external_probe_low[d] = c->external_probe_high[d] = 0.0f;
  }
  // A reading lies within the limit switches plus one period's travel.
  const float angle_box = kLimit + 0.02f * kMaxSpeed;
  c->external_low[0] = -angle_box;
  c->external_high[0] = angle_box;
  c->external_low[1] = -kMaxSpeed;
  c->external_high[1] = kMaxSpeed;
  c->external_probe_low[0] = -kLimit;
  c->external_probe_high[0] = kLimit;
  c->external_probe_low[1] = -kMaxSpeed;
  c->external_probe_high[1] = kMaxSpeed;
  c->external_safe_action = 1;  // voltage 0
  c->external_reward_min = -1.0f;
  c->external_reward_max = 0.0f;
  c->external_horizon = kHorizon;
  return NASDQN_OK;
}

int run_example(void* storage, std::size_t storage_bytes, std::uint8_t* blob, std::size_t blob_capacity,
                RunResult* out) {
  nasdqn_trainer_config config;
  int s = example_config(&config);
  if (s == NASDQN_OK) s = nasdqn_trainer_storage_bytes(&config, &out->storage_bytes);
  nasdqn_trainer* trainer = nullptr;
  if (s == NASDQN_OK) s = nasdqn_trainer_init(storage, storage_bytes, &config, &trainer);
  if (s != NASDQN_OK) return s;

  Rig rig;
  rig_seed(&rig, 2024u);
  float reading[kObservations];
  nasdqn::Hasher hash;
  for (std::uint32_t episode = 0; episode < kEpisodes; ++episode) {
    // The loop a firmware runs once per period.
    rig_reset(&rig, reading);
    float episode_return = 0.0f;
    for (int ended = 0; !ended;) {
      std::uint32_t action = 0;
      s = nasdqn_trainer_act(trainer, reading, kObservations, &action);
      if (s != NASDQN_OK) return s;
      const RigStep step = rig_apply(&rig, action, reading);
      s = nasdqn_trainer_tell(trainer, step.reward, reading, kObservations, step.terminated, step.truncated, &ended);
      if (s != NASDQN_OK) return s;
      episode_return = episode_return + step.reward;
    }
    out->returns[episode] = episode_return;
    nasdqn::hash_f32(hash, episode_return);
  }
  nasdqn_trainer_progress progress;
  s = nasdqn_trainer_progress_get(trainer, &progress);
  if (s != NASDQN_OK) return s;
  out->switches = progress.switches;
  std::size_t written = 0;
  s = nasdqn_trainer_policy_blob(trainer, blob, blob_capacity, &written);
  if (s != NASDQN_OK) return s;
  for (std::size_t k = 0; k < written; ++k) nasdqn::hash_u8(hash, blob[k]);
  out->hash = hash.state;
  return NASDQN_OK;
}

}  // namespace hil
