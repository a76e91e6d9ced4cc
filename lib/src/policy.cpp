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

// What a valid blob says besides its parameters.
struct BlobHeader {
  ArchConfig arch;
  PlantKind plant = PlantKind::kPendulum;
  ObservationBox box;
  std::uint32_t safe_action = kSafeAction;
};

// The plant byte: the kind, and an external plant's safe action above it.
std::uint8_t plant_byte(PlantKind plant, std::uint32_t safe_action) {
  const std::uint32_t high = plant == PlantKind::kExternal ? safe_action << 4 : 0u;
  return static_cast<std::uint8_t>(static_cast<std::uint32_t>(plant) | high);
}

std::size_t params_offset(const ArchConfig& arch) {
  return kPolicyBlobHeaderBytes + 8u * static_cast<std::size_t>(arch.inputs);
}

// Every check of the format, in the order of the bytes; nothing is written.
Status open_blob(const std::uint8_t* data, std::size_t size, BlobHeader* out) {
  if (data == nullptr || size < kPolicyBlobHeaderBytes + 4u) {
    return make_error(StatusCode::kCorruptData, "policy blob is truncated (shorter than its header)");
  }
  for (int k = 0; k < 8; ++k) {
    if (data[k] != kMagic[k]) return make_error(StatusCode::kCorruptData, "not a nasdqn policy blob (bad magic)");
  }
  ByteReader r{data + 8, kPolicyBlobHeaderBytes - 8, 0, false};
  const std::uint32_t version = r.u32();
  BlobHeader h;
  h.arch.layers = r.u16();
  h.arch.units = r.u16();
  const std::uint8_t activation = r.u8();
  const std::uint8_t plant = r.u8();
  h.arch.inputs = r.u8();
  h.arch.outputs = r.u8();
  const std::uint32_t count = r.u32();
  if (version != kPolicyBlobVersion) {
    return make_error(StatusCode::kVersionMismatch,
                      version == 1u ? "policy blob format version 1 is not supported (this build reads version 2; "
                                      "version 1 predates the plant in the blob: export the policy again)"
                                    : "policy blob format version is not supported (this build reads version 2)");
  }
  if (activation >= static_cast<std::uint8_t>(kActivationCount)) {
    return make_error(StatusCode::kCorruptData, "policy blob activation is not relu, tanh or leaky_relu");
  }
  h.arch.activation = static_cast<Activation>(activation);
  if (!arch_validate(h.arch).ok()) {
    return make_error(StatusCode::kCorruptData, "policy blob architecture is out of range");
  }
  const std::uint8_t kind = plant & 0x0Fu;
  const std::uint8_t high = static_cast<std::uint8_t>(plant >> 4);
  if (kind >= static_cast<std::uint8_t>(kPlantKindCount)) {
    return make_error(StatusCode::kCorruptData, "policy blob names no plant the library knows");
  }
  h.plant = static_cast<PlantKind>(kind);
  if (h.plant == PlantKind::kExternal) {
    // Its sizes are its own: any the networks can have, the library's bounds.
    if (h.arch.inputs < 1u || h.arch.inputs > kMaxObservationSize || h.arch.outputs < 2u ||
        h.arch.outputs > kMaxActionCount || high >= h.arch.outputs) {
      return make_error(StatusCode::kCorruptData,
                        "policy blob of an external plant has sizes or a safe action out of range");
    }
    h.safe_action = high;
  } else {
    PlantConfig defaults;
    defaults.kind = h.plant;
    const PlantSpec spec = plant_spec(defaults);
    if (high != 0u) return make_error(StatusCode::kCorruptData, "policy blob plant byte has bits a built-in plant never sets");
    if (h.arch.inputs != spec.observation_size || h.arch.outputs != spec.action_count) {
      return make_error(StatusCode::kCorruptData, "policy blob sizes are not its plant's observation size and action count");
    }
    h.safe_action = spec.safe_action;
  }
  if (count != param_count(h.arch)) {
    return make_error(StatusCode::kCorruptData, "policy blob parameter count does not match its architecture");
  }
  const std::size_t expected = policy_blob_size(h.arch);
  if (size < expected) return make_error(StatusCode::kCorruptData, "policy blob is truncated");
  if (size > expected) return make_error(StatusCode::kCorruptData, "policy blob has trailing bytes");
  if (crc32(data, size - 4u) != get_u32_le(data + size - 4u)) {
    return make_error(StatusCode::kCorruptData, "policy blob CRC-32 mismatch (corrupted data)");
  }
  ByteReader b{data + kPolicyBlobHeaderBytes, 8u * h.arch.inputs, 0, false};
  for (std::uint32_t d = 0; d < h.arch.inputs; ++d) h.box.low[d] = b.f32();
  for (std::uint32_t d = 0; d < h.arch.inputs; ++d) h.box.high[d] = b.f32();
  for (std::uint32_t d = 0; d < h.arch.inputs; ++d) {
    // NaN bounds fail this too.
    if (!(h.box.low[d] < h.box.high[d])) {
      return make_error(StatusCode::kCorruptData, "policy blob observation box has a lower bound not below its upper");
    }
  }
  ByteReader p{data + params_offset(h.arch), size - params_offset(h.arch) - 4u, 0, false};
  for (std::size_t k = 0; k < count; ++k) {
    if (!is_finite(p.f32())) return make_error(StatusCode::kNonFinite, "policy blob parameters must be finite");
  }
  *out = h;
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
inline bool within_pendulum_limits(const ObservationLimits& limits, const float* observation) {
  const float c = observation[0];
  const float s = observation[1];
  const float w = observation[2];
  const float unit = 1.0f + limits.tolerance;
  const float speed = limits.max_speed + limits.tolerance;
  return c >= -unit && c <= unit && s >= -unit && s <= unit && w >= -speed && w <= speed;
}

// Any other plant's test: every value finite and within its box widened by
// the tolerance (an unbounded component's bound is Inf: finite suffices).
bool within_box(const Policy& p, const float* observation) {
  const float tolerance = p.limits.tolerance;
  for (std::uint32_t d = 0; d < p.net.arch.inputs; ++d) {
    const float x = observation[d];
    if (!is_finite(x) || !(x >= p.box.low[d] - tolerance) || !(x <= p.box.high[d] + tolerance)) return false;
  }
  return true;
}

bool within_limits(const Policy& p, const float* observation) {
  return p.plant == PlantKind::kPendulum ? within_pendulum_limits(p.limits, observation) : within_box(p, observation);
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
  if (within_pendulum_limits(limits, observation)) return ok_status();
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
                   std::size_t scratch_bytes, const ObservationLimits& limits, const PlantConfig& plant) {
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
  NASDQN_RETURN_IF_ERROR(plant_validate(plant));
  const PlantSpec spec = plant_spec(plant);
  if (arch.inputs != spec.observation_size || arch.outputs != spec.action_count) {
    return make_error(StatusCode::kInvalidArgument, "network sizes are not the plant's observation size and action count");
  }
  Policy p = make_policy(arch, params, static_cast<float*>(scratch), limits);
  p.plant = plant.kind;
  p.box = observation_box_of(plant);
  p.safe_action = spec.safe_action;
  *policy = p;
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
  } else if (!within_limits(policy, observation)) {
    if (policy.plant == PlantKind::kPendulum) {
      s = observation_check(policy.limits, observation);
    } else {
      bool finite = true;
      for (std::uint32_t d = 0; d < policy.net.arch.inputs; ++d) finite = finite && is_finite(observation[d]);
      s = make_error(StatusCode::kInvalidObservation, finite ? "observation lies outside the plant's box +- tolerance"
                                                             : "observation holds a NaN or an Inf");
    }
  }
  if (!s.ok()) {
    if (action != nullptr) *action = policy_safe_action(policy);
    write_refused_q(q_out, policy.net.arch.outputs);
    return s;
  }
  float q[kMaxActionCount];
  *action = policy_q_values(policy, observation, q_out != nullptr ? q_out : q);
  return ok_status();
}

namespace {
Status write_blob(const MlpView& net, PlantKind plant, std::uint32_t safe_action, const ObservationBox& box,
                  std::uint8_t* out, std::size_t capacity, std::size_t* written) {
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
  w.u8(plant_byte(plant, safe_action));
  w.u8(net.arch.inputs);
  w.u8(net.arch.outputs);
  w.u32(static_cast<std::uint32_t>(n));
  for (std::uint32_t d = 0; d < net.arch.inputs; ++d) w.f32(box.low[d]);
  for (std::uint32_t d = 0; d < net.arch.inputs; ++d) w.f32(box.high[d]);
  for (std::size_t k = 0; k < n; ++k) w.f32(net.params[k]);
  w.u32(crc32(out, w.pos));
  if (written != nullptr) *written = w.pos;
  return ok_status();
}
}  // namespace

Status policy_blob_save(const MlpView& net, std::uint8_t* out, std::size_t capacity, std::size_t* written,
                        const PlantConfig& plant) {
  if (net.params == nullptr) return make_error(StatusCode::kInvalidArgument, "network parameters are null");
  NASDQN_RETURN_IF_ERROR(arch_validate(net.arch));
  NASDQN_RETURN_IF_ERROR(plant_validate(plant));
  const PlantSpec spec = plant_spec(plant);
  if (net.arch.inputs != spec.observation_size || net.arch.outputs != spec.action_count) {
    return make_error(StatusCode::kInvalidArgument, "network sizes are not the plant's observation size and action count");
  }
  return write_blob(net, plant.kind, spec.safe_action, observation_box_of(plant), out, capacity, written);
}

Status policy_save(const Policy& policy, std::uint8_t* out, std::size_t capacity, std::size_t* written) {
  if (policy.net.params == nullptr) return make_error(StatusCode::kInvalidArgument, "network parameters are null");
  NASDQN_RETURN_IF_ERROR(arch_validate(policy.net.arch));
  return write_blob(policy.net, policy.plant, policy.safe_action, policy.box, out, capacity, written);
}

Status policy_blob_arch(const std::uint8_t* bytes, std::size_t size, ArchConfig* arch) {
  if (arch == nullptr) return make_error(StatusCode::kInvalidArgument, "policy blob arch output is null");
  BlobHeader h;
  NASDQN_RETURN_IF_ERROR(open_blob(bytes, size, &h));
  *arch = h.arch;
  return ok_status();
}

Status policy_blob_plant(const std::uint8_t* bytes, std::size_t size, PlantKind* plant) {
  if (plant == nullptr) return make_error(StatusCode::kInvalidArgument, "policy blob plant output is null");
  BlobHeader h;
  NASDQN_RETURN_IF_ERROR(open_blob(bytes, size, &h));
  *plant = h.plant;
  return ok_status();
}

std::uint32_t policy_safe_action(const Policy& policy) { return policy.safe_action; }

ObservationBox observation_box_of(const PlantConfig& plant) {
  const PlantSpec spec = plant_spec(plant);
  ObservationBox box;
  for (std::uint32_t d = 0; d < spec.observation_size; ++d) {
    box.low[d] = spec.observation_low[d];
    box.high[d] = spec.observation_high[d];
  }
  return box;
}

Status policy_init_from_blob(Policy* policy, const std::uint8_t* bytes, std::size_t size, void* storage,
                             std::size_t storage_bytes, const ObservationLimits& limits) {
  if (policy == nullptr) return make_error(StatusCode::kInvalidArgument, "policy is null");
  BlobHeader h;
  NASDQN_RETURN_IF_ERROR(open_blob(bytes, size, &h));
  const ArchConfig& arch = h.arch;
  NASDQN_RETURN_IF_ERROR(check_storage(storage, storage_bytes, policy_storage_bytes(arch)));
  NASDQN_RETURN_IF_ERROR(observation_limits_validate(limits));
  float* params = static_cast<float*>(storage);
  const std::size_t n = param_count(arch);
  ByteReader r{bytes + params_offset(arch), n * 4u, 0, false};
  for (std::size_t k = 0; k < n; ++k) params[k] = r.f32();
  Policy p = make_policy(arch, params, params + n, limits);
  p.plant = h.plant;
  p.box = h.box;
  p.safe_action = h.safe_action;
  *policy = p;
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
  if (!plant_simulated(plant)) {
    return make_error(StatusCode::kInvalidArgument,
                      "an external plant cannot be simulated here: evaluate the policy on the plant itself");
  }
  const PlantSpec spec = plant_spec(plant);
  if (policy.net.arch.inputs != spec.observation_size || policy.net.arch.outputs != spec.action_count) {
    return make_error(StatusCode::kInvalidArgument, "the policy's sizes are not the plant's observation size and action count");
  }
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
