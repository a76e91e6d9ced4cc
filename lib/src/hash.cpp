#include "nasdqn/hash.h"

#include "nasdqn/crc32.h"

#include <cstring>

namespace nasdqn {

void hash_u8(Hasher& h, std::uint8_t v) {
  h.state ^= v;
  h.state *= 0x100000001B3ull;
}

void hash_u32(Hasher& h, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) hash_u8(h, static_cast<std::uint8_t>(v >> (8 * k)));
}

void hash_u64(Hasher& h, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) hash_u8(h, static_cast<std::uint8_t>(v >> (8 * k)));
}

void hash_f32(Hasher& h, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  hash_u32(h, bits);
}

void hash_floats(Hasher& h, const float* values, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) hash_f32(h, values[k]);
}

void hash_arch(Hasher& h, const ArchConfig& arch) {
  hash_u32(h, arch.layers);
  hash_u32(h, arch.units);
  hash_u8(h, static_cast<std::uint8_t>(arch.activation));
}

void hash_mlp(Hasher& h, const MlpView& net) {
  hash_arch(h, net.arch);
  hash_floats(h, net.params, param_count(net.arch));
}

void hash_episode(Hasher& h, const EpisodeRecord& r) {
  hash_u32(h, r.episode);
  hash_f32(h, r.episode_return);
  hash_u32(h, r.arch_index);
  hash_arch(h, r.arch);
  hash_u32(h, r.steps);
  hash_u32(h, r.updates);
  hash_f32(h, r.epsilon);
}

void hash_decision(Hasher& h, const DecisionRecord& r) {
  hash_u32(h, r.update);
  hash_u32(h, r.episode);
  hash_u32(h, r.previous_index);
  hash_f32(h, r.interval_score);
  hash_u32(h, r.interval_episodes);
  hash_u8(h, r.score_updated ? 1u : 0u);
  const SampleTrace& s = r.sample;
  hash_f32(h, s.epsilon);
  hash_f32(h, s.explore_draw);
  hash_u8(h, s.explored ? 1u : 0u);
  hash_f32(h, s.choice_draw);
  hash_u32(h, s.best_count);
  for (std::uint32_t k = 0; k < s.best_count && k < kMaxTopK; ++k) {
    hash_u32(h, s.best_index[k]);
    hash_f32(h, s.best_score[k]);
    hash_f32(h, s.best_z[k]);
    hash_f32(h, s.best_prob[k]);
  }
  hash_u32(h, s.chosen);
  hash_f32(h, r.epsilon_after);
  hash_u8(h, r.switched ? 1u : 0u);
  hash_f32(h, r.q_drift_max);
  hash_f32(h, r.q_drift_mean);
  hash_u32(h, r.replay_before);
  hash_u32(h, r.replay_after);
  // The transfer fields only outside Algorithm 1's own mode: an overlap
  // record hashes exactly as it did before the modes existed, so the
  // paper's golden hashes did not move when they were added.
  if (r.transfer_mode != TransferMode::kOverlap) {
    hash_u8(h, static_cast<std::uint8_t>(r.transfer_mode));
    hash_u8(h, r.transfer_exact ? 1u : 0u);
    hash_f32(h, r.q_drift_rel_rmse);
    hash_f32(h, r.greedy_agreement);
    hash_u32(h, r.distill_steps);
    hash_f32(h, r.q_drift_max_after);
    hash_f32(h, r.q_drift_mean_after);
    hash_f32(h, r.q_drift_rel_rmse_after);
    hash_f32(h, r.greedy_agreement_after);
    hash_u8(h, r.refused ? 1u : 0u);
  }
  if (r.grow_check) {
    hash_f32(h, r.eval_mean);
    hash_f32(h, r.eval_std);
    hash_f32(h, r.rung_best);
    hash_f32(h, r.improvement);
    hash_f32(h, r.tolerance_return);
    hash_f32(h, r.headroom);
    const std::uint8_t flags = static_cast<std::uint8_t>((r.plateau ? 1u : 0u) | (r.at_ceiling ? 2u : 0u) |
                                                         (r.helped ? 4u : 0u) | (r.grew ? 8u : 0u) |
                                                         (r.frozen ? 16u : 0u));
    hash_u8(h, flags);
  }
  if (r.race_check) {
    hash_u8(h, r.race_candidates);
    for (std::uint32_t k = 0; k < r.race_candidates && k < kMaxRaceCandidates; ++k) {
      hash_u32(h, r.race_config[k]);
      hash_f32(h, r.race_eval_mean[k]);
      hash_f32(h, r.race_eval_std[k]);
      hash_u32(h, r.race_macs[k]);
      hash_f32(h, r.race_score[k]);
    }
    hash_u8(h, r.race_chosen);
    hash_u8(h, r.promoted ? 1u : 0u);
    hash_u8(h, r.race_nominated);
  }
}

// Bit by bit, no table: 1 KiB less flash on a microcontroller, and a
// checkpoint or blob is checked once per load.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t k = 0; k < size; ++k) {
    crc ^= data[k];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

}  // namespace nasdqn
