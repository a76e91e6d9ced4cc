#include "nasdqn/policy.h"

#include <cstring>

#include "bytes.h"
#include "checks.h"
#include "nasdqn/crc32.h"
#include "nasdqn/dmath.h"

namespace nasdqn {
namespace {

constexpr std::uint8_t kMagic[8] = {'N', 'D', 'Q', 'N', 'P', 'L', 'C', 'Y'};

bool float_aligned(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % kPolicyStorageAlignment == 0u;
}

bool all_finite(const float* v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    if (!is_finite(v[k])) return false;
  }
  return true;
}

std::uint32_t get_u32_le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

Status check_storage(const void* block, std::size_t bytes, std::size_t needed) {
  if (block == nullptr) return make_error(StatusCode::kInvalidArgument, "policy storage is null");
  if (!float_aligned(block)) return make_error(StatusCode::kInvalidArgument, "policy storage must be aligned for float");
  if (bytes < needed) {
    return make_error(StatusCode::kBufferTooSmall, "policy storage is smaller than the policy needs");
  }
  return ok_status();
}

// Every check of the format, in the order of the bytes; nothing is written.
Status open_blob(const std::uint8_t* data, std::size_t size, ArchConfig* arch_out) {
  if (data == nullptr || size < kPolicyBlobHeaderBytes + 4u) {
    return make_error(StatusCode::kCorruptData, "policy blob is truncated (shorter than its header)");
  }
  for (int k = 0; k < 8; ++k) {
    if (data[k] != kMagic[k]) return make_error(StatusCode::kCorruptData, "not a nasdqn policy blob (bad magic)");
  }
  ByteReader r{data + 8, kPolicyBlobHeaderBytes - 8, 0, false};
  const std::uint32_t version = r.u32();
  ArchConfig arch;
  arch.layers = r.u16();
  arch.units = r.u16();
  const std::uint8_t activation = r.u8();
  const std::uint8_t reserved[3] = {r.u8(), r.u8(), r.u8()};
  const std::uint32_t count = r.u32();
  if (version != kPolicyBlobVersion) {
    return make_error(StatusCode::kVersionMismatch, "policy blob format version is not supported");
  }
  if (activation >= static_cast<std::uint8_t>(kActivationCount)) {
    return make_error(StatusCode::kCorruptData, "policy blob activation is not relu, tanh or leaky_relu");
  }
  arch.activation = static_cast<Activation>(activation);
  if (!arch_validate(arch).ok()) {
    return make_error(StatusCode::kCorruptData, "policy blob architecture is out of range");
  }
  if (count != param_count(arch)) {
    return make_error(StatusCode::kCorruptData, "policy blob parameter count does not match its architecture");
  }
  const std::size_t expected = policy_blob_size(arch);
  if (size < expected) return make_error(StatusCode::kCorruptData, "policy blob is truncated");
  if (size > expected) return make_error(StatusCode::kCorruptData, "policy blob has trailing bytes");
  if (crc32(data, size - 4u) != get_u32_le(data + size - 4u)) {
    return make_error(StatusCode::kCorruptData, "policy blob CRC-32 mismatch (corrupted data)");
  }
  if (reserved[0] != 0u || reserved[1] != 0u || reserved[2] != 0u) {
    return make_error(StatusCode::kCorruptData, "policy blob reserved bytes are not 0");
  }
  ByteReader p{data + kPolicyBlobHeaderBytes, size - kPolicyBlobHeaderBytes - 4u, 0, false};
  for (std::size_t k = 0; k < count; ++k) {
    if (!is_finite(p.f32())) return make_error(StatusCode::kNonFinite, "policy blob parameters must be finite");
  }
  *arch_out = arch;
  return ok_status();
}

// Built from the bits, so that a refused call's Q-values are the same
// pattern on every compiler and target.
void write_refused_q(float* q_out, std::uint32_t actions) {
  if (q_out == nullptr) return;
  float q;
  std::memcpy(&q, &kRefusedQBits, sizeof q);
  for (std::uint32_t a = 0; a < actions; ++a) q_out[a] = q;
}

// observation_check's test without the reason, for the hot path. A NaN
// fails every comparison and an Inf lies beyond every (finite) bound, so
// this one test refuses every invalid class; only a refusal pays for
// naming the reason.
inline bool within_limits(const ObservationLimits& limits, const float* observation) {
  const float c = observation[0];
  const float s = observation[1];
  const float w = observation[2];
  const float unit = 1.0f + limits.tolerance;
  const float speed = limits.max_speed + limits.tolerance;
  return c >= -unit && c <= unit && s >= -unit && s <= unit && w >= -speed && w <= speed;
}

Policy make_policy(const ArchConfig& arch, const float* params, float* scratch, const ObservationLimits& limits) {
  Policy p;
  p.net.arch = arch;
  // mlp_forward reads the parameters through a const view only; the const
  // is dropped here so flash-resident weights can be viewed without a copy.
  p.net.params = const_cast<float*>(params);
  p.scratch_a = scratch;
  p.scratch_b = scratch + arch.units;
  p.limits = limits;
  return p;
}

}  // namespace

Status observation_limits_validate(const ObservationLimits& limits) {
  NASDQN_RETURN_IF_ERROR(check_positive(limits.max_speed, "observation limits: max_speed must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(limits.tolerance, "observation limits: tolerance must be finite and > 0"));
  // A bound that rounds to Inf would accept an Inf reading.
  if (!is_finite(limits.max_speed + limits.tolerance) || !is_finite(1.0f + limits.tolerance)) {
    return make_error(StatusCode::kNonFinite, "observation limits: max_speed + tolerance must be finite");
  }
  return ok_status();
}

Status observation_check(const ObservationLimits& limits, const float* observation) {
  if (within_limits(limits, observation)) return ok_status();
  const float c = observation[0];
  const float s = observation[1];
  const float w = observation[2];
  const float speed = limits.max_speed + limits.tolerance;
  if (!is_finite(c) || !is_finite(s) || !is_finite(w)) {
    return make_error(StatusCode::kInvalidObservation, "observation holds a NaN or an Inf");
  }
  if (!(w >= -speed && w <= speed)) {
    return make_error(StatusCode::kInvalidObservation, "observation |omega| exceeds max_speed + tolerance");
  }
  return make_error(StatusCode::kInvalidObservation, "observation cos or sin theta lies outside [-1, 1] +- tolerance");
}

Status policy_init(Policy* policy, const ArchConfig& arch, const float* params, std::size_t count, void* scratch,
                   std::size_t scratch_bytes, const ObservationLimits& limits) {
  if (policy == nullptr) return make_error(StatusCode::kInvalidArgument, "policy is null");
  NASDQN_RETURN_IF_ERROR(arch_validate(arch));
  if (params == nullptr) return make_error(StatusCode::kInvalidArgument, "policy parameters are null");
  if (!float_aligned(params)) {
    return make_error(StatusCode::kInvalidArgument, "policy parameters must be aligned for float");
  }
  if (count != param_count(arch)) {
    return make_error(StatusCode::kInvalidArgument, "policy parameter count does not match the architecture");
  }
  NASDQN_RETURN_IF_ERROR(check_storage(scratch, scratch_bytes, policy_scratch_bytes(arch)));
  if (!all_finite(params, count)) return make_error(StatusCode::kNonFinite, "policy parameters must be finite");
  NASDQN_RETURN_IF_ERROR(observation_limits_validate(limits));
  *policy = make_policy(arch, params, static_cast<float*>(scratch), limits);
  return ok_status();
}

Status policy_set_observation_limits(Policy& policy, const ObservationLimits& limits) {
  NASDQN_RETURN_IF_ERROR(observation_limits_validate(limits));
  policy.limits = limits;
  return ok_status();
}

std::uint32_t policy_act(Policy& policy, const float* observation) {
  float q[kMaxActionCount];
  return policy_q_values(policy, observation, q);
}

std::uint32_t policy_q_values(Policy& policy, const float* observation, float* q_out) {
  // The trainer's forward pass, batch 1 (dqn_select_action, trainer_q_values).
  mlp_forward(policy.net, observation, 1, policy.scratch_a, policy.scratch_b, q_out);
  return argmax_action(q_out, policy.net.arch.outputs);
}

Status policy_act_checked(Policy& policy, const float* observation, std::uint32_t* action, float* q_out) {
  Status s = ok_status();
  if (observation == nullptr || action == nullptr) {
    s = make_error(StatusCode::kInvalidArgument, "policy_act_checked: observation and action must not be null");
  } else if (policy.net.params == nullptr || policy.scratch_a == nullptr) {
    s = make_error(StatusCode::kFailedPrecondition, "policy is not initialised");
  } else if (!within_limits(policy.limits, observation)) {
    s = observation_check(policy.limits, observation);
  }
  if (!s.ok()) {
    if (action != nullptr) *action = kSafeAction;
    write_refused_q(q_out, policy.net.arch.outputs);
    return s;
  }
  float q[kMaxActionCount];
  *action = policy_q_values(policy, observation, q_out != nullptr ? q_out : q);
  return ok_status();
}

Status policy_blob_save(const MlpView& net, std::uint8_t* out, std::size_t capacity, std::size_t* written) {
  if (net.params == nullptr) return make_error(StatusCode::kInvalidArgument, "network parameters are null");
  NASDQN_RETURN_IF_ERROR(arch_validate(net.arch));
  if (net.arch.inputs != kObservationSize || net.arch.outputs != kActionCount) {
    return make_error(StatusCode::kInvalidArgument,
                      "policy blob version 1 holds networks of the pendulum's sizes (3 observations, 3 actions)");
  }
  const std::size_t total = policy_blob_size(net.arch);
  if (out == nullptr || capacity < total) {
    return make_error(StatusCode::kBufferTooSmall, "policy blob buffer is smaller than policy_blob_size()");
  }
  const std::size_t n = param_count(net.arch);
  if (!all_finite(net.params, n)) return make_error(StatusCode::kNonFinite, "policy parameters must be finite");
  ByteWriter w{out, 0};
  w.bytes(kMagic, 8);
  w.u32(kPolicyBlobVersion);
  w.u16(net.arch.layers);
  w.u16(net.arch.units);
  w.u8(static_cast<std::uint8_t>(net.arch.activation));
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.u32(static_cast<std::uint32_t>(n));
  for (std::size_t k = 0; k < n; ++k) w.f32(net.params[k]);
  w.u32(crc32(out, w.pos));
  if (written != nullptr) *written = w.pos;
  return ok_status();
}

Status policy_blob_arch(const std::uint8_t* bytes, std::size_t size, ArchConfig* arch) {
  if (arch == nullptr) return make_error(StatusCode::kInvalidArgument, "policy blob arch output is null");
  return open_blob(bytes, size, arch);
}

Status policy_init_from_blob(Policy* policy, const std::uint8_t* bytes, std::size_t size, void* storage,
                             std::size_t storage_bytes, const ObservationLimits& limits) {
  if (policy == nullptr) return make_error(StatusCode::kInvalidArgument, "policy is null");
  ArchConfig arch;
  NASDQN_RETURN_IF_ERROR(open_blob(bytes, size, &arch));
  NASDQN_RETURN_IF_ERROR(check_storage(storage, storage_bytes, policy_storage_bytes(arch)));
  NASDQN_RETURN_IF_ERROR(observation_limits_validate(limits));
  float* params = static_cast<float*>(storage);
  const std::size_t n = param_count(arch);
  ByteReader r{bytes + kPolicyBlobHeaderBytes, n * 4u, 0, false};
  for (std::size_t k = 0; k < n; ++k) params[k] = r.f32();
  *policy = make_policy(arch, params, params + n, limits);
  return ok_status();
}

void return_stats_add(ReturnStats& s, float x) {
  s.count += 1u;
  const float delta = x - s.mean;
  s.mean = s.mean + delta / static_cast<float>(s.count);
  s.m2 = s.m2 + delta * (x - s.mean);
  if (s.count == 1u || x < s.min) s.min = x;
  if (s.count == 1u || x > s.max) s.max = x;
}

float return_stats_std(const ReturnStats& s) {
  if (s.count == 0u) return 0.0f;
  // m2 is non-negative in exact arithmetic; rounding (x - mean_new when the
  // new mean rounds past x) can leave it a hair below 0, hence the clamp.
  const float variance = s.m2 / static_cast<float>(s.count);
  return dmath::sqrt(variance > 0.0f ? variance : 0.0f);
}

float policy_rollout(Policy& policy, const PlantConfig& plant, PlantState state) {
  state.t = 0;
  const std::uint32_t size = plant_spec(plant).observation_size;
  float observation[kMaxObservationSize];
  plant_observe(plant, state, observation);
  float episode_return = 0.0f;
  for (bool over = false; !over;) {
    const std::uint32_t action = policy_act(policy, observation);
    const PlantStep step = plant_step(plant, &state, action);
    episode_return = episode_return + step.reward;
    for (std::uint32_t d = 0; d < size; ++d) observation[d] = step.observation[d];
    over = step.terminated || step.truncated;
  }
  return episode_return;
}

Status policy_evaluate(Policy& policy, const PlantConfig& plant, Rng& initial_rng, std::uint32_t episodes,
                       ReturnStats* out) {
  if (out == nullptr) return make_error(StatusCode::kInvalidArgument, "evaluation output is null");
  if (policy.net.params == nullptr || policy.scratch_a == nullptr) {
    return make_error(StatusCode::kFailedPrecondition, "policy is not initialised");
  }
  NASDQN_RETURN_IF_ERROR(plant_validate(plant));
  if (episodes == 0u) return make_error(StatusCode::kInvalidArgument, "evaluation episodes must be >= 1");
  ReturnStats stats;
  for (std::uint32_t e = 0; e < episodes; ++e) {
    const PlantState initial = plant_reset(plant, initial_rng);
    return_stats_add(stats, policy_rollout(policy, plant, initial));
  }
  *out = stats;
  return ok_status();
}

}  // namespace nasdqn
