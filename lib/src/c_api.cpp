// The C interface (nasdqn/nasdqn.h): thin wrappers over the C++ API. Each
// handle is a struct placed at the 64-byte-aligned start of the caller's
// storage, followed by the memory the C++ object needs; nothing allocates
// (placement new only constructs).
#include "nasdqn/nasdqn.h"

#include <cstring>
#include <new>

#include "nasdqn/agents.h"
#include "nasdqn/config_fields.h"
#include "nasdqn/mcu_profile.h"
#include "nasdqn/policy.h"
#include "nasdqn/trainer.h"

struct nasdqn_policy {
  nasdqn::Policy policy;
};

struct nasdqn_trainer {
  nasdqn::Trainer trainer;
  float last_return = 0.0f;
};

namespace {

using nasdqn::Status;
using nasdqn::StatusCode;

static_assert(NASDQN_OK == static_cast<int>(StatusCode::kOk), "C status codes follow StatusCode");
static_assert(NASDQN_INVALID_ARGUMENT == static_cast<int>(StatusCode::kInvalidArgument), "");
static_assert(NASDQN_NON_FINITE == static_cast<int>(StatusCode::kNonFinite), "");
static_assert(NASDQN_CAPACITY_EXCEEDED == static_cast<int>(StatusCode::kCapacityExceeded), "");
static_assert(NASDQN_BUFFER_TOO_SMALL == static_cast<int>(StatusCode::kBufferTooSmall), "");
static_assert(NASDQN_CORRUPT_DATA == static_cast<int>(StatusCode::kCorruptData), "");
static_assert(NASDQN_VERSION_MISMATCH == static_cast<int>(StatusCode::kVersionMismatch), "");
static_assert(NASDQN_FAILED_PRECONDITION == static_cast<int>(StatusCode::kFailedPrecondition), "");
static_assert(NASDQN_INVALID_OBSERVATION == static_cast<int>(StatusCode::kInvalidObservation), "");
static_assert(NASDQN_SAFE_ACTION == nasdqn::kSafeAction, "the C safe action is the C++ one");
static_assert(NASDQN_RELU == static_cast<int>(nasdqn::Activation::kRelu) &&
                  NASDQN_TANH == static_cast<int>(nasdqn::Activation::kTanh) &&
                  NASDQN_LEAKY_RELU == static_cast<int>(nasdqn::Activation::kLeakyRelu),
              "C activations follow Activation");
static_assert(NASDQN_PLANT_EXTERNAL == static_cast<int>(nasdqn::PlantKind::kExternal) &&
                  NASDQN_MAX_OBSERVATIONS == static_cast<int>(nasdqn::kMaxObservationSize),
              "the C external plant follows ExternalPlantConfig");
static_assert(NASDQN_PLANT_PENDULUM == static_cast<int>(nasdqn::PlantKind::kPendulum) &&
                  NASDQN_PLANT_CARTPOLE == static_cast<int>(nasdqn::PlantKind::kCartPole) &&
                  NASDQN_PLANT_MOUNTAINCAR == static_cast<int>(nasdqn::PlantKind::kMountainCar) &&
                  NASDQN_PLANT_ACROBOT == static_cast<int>(nasdqn::PlantKind::kAcrobot),
              "C plants follow PlantKind");
static_assert(NASDQN_AGENT_NAS == static_cast<int>(nasdqn::AgentKind::kNasDqn) &&
                  NASDQN_AGENT_RANDOM == static_cast<int>(nasdqn::AgentKind::kRandomNas) &&
                  NASDQN_AGENT_FIXED == static_cast<int>(nasdqn::AgentKind::kFixed) &&
                  NASDQN_AGENT_GROW == static_cast<int>(nasdqn::AgentKind::kGrow),
              "C agents follow AgentKind");

// Every handle starts 64-byte aligned (the trainer's block needs it), so a
// storage size carries up to kAlign - 1 bytes of padding.
constexpr std::size_t kAlign = nasdqn::kStorageAlignment;
constexpr std::size_t kPadding = kAlign - 1u;

constexpr std::size_t round_up(std::size_t n) { return (n + kAlign - 1u) / kAlign * kAlign; }
constexpr std::size_t kPolicyHandleBytes = round_up(sizeof(nasdqn_policy));
constexpr std::size_t kTrainerHandleBytes = round_up(sizeof(nasdqn_trainer));

int code(const Status& s) { return static_cast<int>(s.code); }
constexpr int kNull = NASDQN_INVALID_ARGUMENT;
// The named agent (nasdqn/agents.h) each C agent is: FIXED is the medium
// baseline.
const char* preset_of_c_agent(std::uint32_t agent) {
  static const char* const kNames[] = {"nas", "random", "medium", "grow"};
  return kNames[agent];
}


// The Q-values of a refused call (nasdqn.h): those policy_act_checked writes.
void refused_q(float* q_out, std::uint32_t actions = nasdqn::kActionCount) {
  if (q_out == nullptr) return;
  float q;
  std::memcpy(&q, &nasdqn::kRefusedQBits, sizeof q);
  for (std::uint32_t a = 0; a < actions; ++a) q_out[a] = q;
}

// The aligned start of `storage` and the bytes left after it, or null when
// the padding alone does not fit.
unsigned char* aligned_start(void* storage, std::size_t bytes, std::size_t* left) {
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(storage);
  const std::size_t pad = static_cast<std::size_t>((kAlign - at % kAlign) % kAlign);
  if (bytes < pad) return nullptr;
  *left = bytes - pad;
  return static_cast<unsigned char*>(storage) + pad;
}

bool to_arch(const nasdqn_arch* a, nasdqn::ArchConfig* out) {
  if (a == nullptr || a->activation >= static_cast<std::uint8_t>(nasdqn::kActivationCount)) return false;
  out->layers = a->layers;
  out->units = a->units;
  out->activation = static_cast<nasdqn::Activation>(a->activation);
  return nasdqn::arch_validate(*out).ok();
}

nasdqn_arch from_arch(const nasdqn::ArchConfig& a) {
  nasdqn_arch out;
  out.layers = a.layers;
  out.units = a.units;
  out.activation = static_cast<std::uint8_t>(a.activation);
  return out;
}

// A trainer's network with its plant, or a policy's with its own box.
int write_blob(const nasdqn::MlpView& net, const nasdqn::PlantConfig* plant, const nasdqn::Policy* policy,
               std::uint8_t* out, std::size_t capacity, std::size_t* written) {
  if (written == nullptr) return kNull;
  const std::size_t need = nasdqn::policy_blob_size(net.arch);
  if (out == nullptr || capacity < need) {
    *written = need;
    return NASDQN_BUFFER_TOO_SMALL;
  }
  if (policy != nullptr) return code(nasdqn::policy_save(*policy, out, capacity, written));
  return code(nasdqn::policy_blob_save(net, out, capacity, written, *plant));
}

// Whether agents of `agent`'s kind read the field `name` (the field table
// says which agents read what).
bool reads(const char* name, nasdqn::AgentKind agent) {
  return nasdqn::config_field_used_by(*nasdqn::config_field_find(name), agent);
}

// One scalar field between its C member and its C++ one, in either
// direction: floats and integers as they are, bool and enum as uint32_t.
void copy_scalar(const nasdqn::ConfigField& f, nasdqn::TrainerConfig& t, unsigned char* c_member, bool to_c) {
  const auto move = [&](void* cpp, std::size_t bytes) {
    if (to_c) {
      std::memcpy(c_member, cpp, bytes);
    } else {
      std::memcpy(cpp, c_member, bytes);
    }
  };
  std::uint32_t word = 0;
  switch (f.type) {
    case nasdqn::FieldType::kF32: move(&nasdqn::field_f32(f, t), sizeof(float)); break;
    case nasdqn::FieldType::kU32: move(&nasdqn::field_u32(f, t), sizeof(std::uint32_t)); break;
    case nasdqn::FieldType::kU64: move(&nasdqn::field_u64(f, t), sizeof(std::uint64_t)); break;
    case nasdqn::FieldType::kBool:
      word = nasdqn::field_bool(f, t) ? 1u : 0u;
      move(&word, sizeof word);
      nasdqn::field_bool(f, t) = word != 0u;
      break;
    case nasdqn::FieldType::kEnum:  // range-checked by the caller, by name
      word = nasdqn::field_enum(f, t);
      move(&word, sizeof word);
      nasdqn::field_enum(f, t) = static_cast<std::uint8_t>(word);
      break;
    case nasdqn::FieldType::kObservationList:
      move(f.at(t), sizeof(float) * nasdqn::kMaxObservationSize);
      break;
    default: break;  // lists and shapes have their own C form
  }
}

// The scalar members of nasdqn_trainer_config are the field table's fields
// with a C offset (nasdqn/config_fields.h); bool and enum fields are
// uint32_t there. Into C++ only the fields the agent reads are copied, so a
// zeroed tail of another agent's fields keeps their defaults; out of C++
// every one is, so _paper and _mcu fill them all.
void scalars_from_c(const nasdqn_trainer_config& c, nasdqn::TrainerConfig& t) {
  std::size_t count = 0;
  const nasdqn::ConfigField* fields = nasdqn::config_fields(&count);
  nasdqn_trainer_config copy = c;  // copy_scalar reads it through a mutable pointer
  unsigned char* base = reinterpret_cast<unsigned char*>(&copy);
  for (std::size_t k = 0; k < count; ++k) {
    const nasdqn::ConfigField& f = fields[k];
    if (f.c_offset < 0 || !nasdqn::config_field_used_by(f, t.agent)) continue;
    // Another plant's description (the external plant's) keeps its defaults.
    if (f.in_file == nasdqn::FieldInFile::kIfPlant && (f.plants >> c.plant & 1u) == 0u) continue;
    copy_scalar(f, t, base + f.c_offset, false);
  }
}

void scalars_to_c(const nasdqn::TrainerConfig& config, nasdqn_trainer_config& c) {
  std::size_t count = 0;
  const nasdqn::ConfigField* fields = nasdqn::config_fields(&count);
  nasdqn::TrainerConfig t = config;  // the accessors take a mutable configuration
  unsigned char* base = reinterpret_cast<unsigned char*>(&c);
  for (std::size_t k = 0; k < count; ++k) {
    if (fields[k].c_offset >= 0) copy_scalar(fields[k], t, base + fields[k].c_offset, true);
  }
}

// The C configuration onto the C++ one (defaults for everything it lacks).
Status to_config(const nasdqn_trainer_config* c, nasdqn::TrainerConfig* out) {
  using nasdqn::make_error;
  if (c == nullptr) return make_error(StatusCode::kInvalidArgument, "trainer config is NULL");
  if (c->agent > NASDQN_AGENT_GROW) {
    return make_error(StatusCode::kInvalidArgument, "agent must be NASDQN_AGENT_NAS, _RANDOM, _FIXED or _GROW");
  }
  if (c->layer_count < 1u || c->layer_count > NASDQN_MAX_LIST || c->unit_count < 1u ||
      c->unit_count > NASDQN_MAX_LIST || c->activation_count < 1u || c->activation_count > 3u) {
    return make_error(StatusCode::kInvalidArgument,
                      "search space lists need 1..8 layers, 1..8 units and 1..3 activations");
  }
  if (c->layer_count * c->unit_count * c->activation_count > nasdqn::kMaxSearchSpace) {
    return make_error(StatusCode::kCapacityExceeded, "search space has more than 64 configurations");
  }
  nasdqn::Activation acts[3];
  for (std::uint32_t k = 0; k < c->activation_count; ++k) {
    if (c->activations[k] >= static_cast<std::uint8_t>(nasdqn::kActivationCount)) {
      return make_error(StatusCode::kInvalidArgument, "activations must be NASDQN_RELU, _TANH or _LEAKY_RELU");
    }
    acts[k] = static_cast<nasdqn::Activation>(c->activations[k]);
  }
  if (c->plant >= static_cast<std::uint32_t>(nasdqn::kPlantKindCount)) {
    return make_error(StatusCode::kInvalidArgument,
                      "plant must be NASDQN_PLANT_PENDULUM, _CARTPOLE, _MOUNTAINCAR, _ACROBOT or _EXTERNAL");
  }
  nasdqn::TrainerConfig t;
  t.agent = static_cast<nasdqn::AgentKind>(c->agent);
  t.space = nasdqn::cartesian_search_space(c->layers, c->layer_count, c->units, c->unit_count, acts,
                                           c->activation_count);
  t.fixed_arch = t.space.configs[0];
  if (reads("grow.ladder", t.agent)) {
    if (c->ladder_count < 1u || c->ladder_count > NASDQN_MAX_LADDER) {
      return make_error(StatusCode::kInvalidArgument, "grow ladder needs 1..8 shapes");
    }
    nasdqn::ArchLadder ladder{};
    for (std::uint32_t k = 0; k < c->ladder_count; ++k) {
      if (!to_arch(&c->ladder[k], &ladder.rungs[k])) {
        return make_error(StatusCode::kInvalidArgument, "grow ladder holds an invalid shape");
      }
    }
    ladder.size = static_cast<std::uint16_t>(c->ladder_count);
    t.grow.ladder = ladder;
  }
  scalars_from_c(*c, t);
  NASDQN_RETURN_IF_ERROR(nasdqn::trainer_config_validate(t));
  *out = t;
  return nasdqn::ok_status();
}

template <typename T, std::size_t N>
std::uint32_t add_unique(T (&list)[N], std::uint32_t count, T value) {
  for (std::uint32_t k = 0; k < count; ++k) {
    if (list[k] == value) return count;
  }
  if (count < N) list[count] = value;
  return count + 1u;
}

// The C++ configuration as C lists; fails when its space is not a
// Cartesian product the lists can express.
int from_config(const nasdqn::TrainerConfig& t, nasdqn_trainer_config* c) {
  nasdqn_trainer_config out = {};
  out.agent = static_cast<std::uint32_t>(t.agent);
  scalars_to_c(t, out);
  out.ladder_count = t.grow.ladder.size;
  for (std::uint16_t k = 0; k < t.grow.ladder.size; ++k) out.ladder[k] = from_arch(t.grow.ladder.rungs[k]);
  // The lists hold the space the agent searches, or the fixed agent's one
  // shape; for an agent that reads neither (grow climbs its ladder) they
  // hold the configuration's space as it is, unchecked.
  const bool searches = reads("space", t.agent);
  const bool fixed = reads("fixed_arch", t.agent);
  nasdqn::SearchSpace space = t.space;
  if (fixed) {
    space = nasdqn::SearchSpace{};
    space.configs[0] = t.fixed_arch;
    space.size = 1;
  }
  for (std::uint16_t k = 0; k < space.size; ++k) {
    const nasdqn::ArchConfig& a = space.configs[k];
    out.layer_count = add_unique(out.layers, out.layer_count, a.layers);
    out.unit_count = add_unique(out.units, out.unit_count, a.units);
    out.activation_count = add_unique(out.activations, out.activation_count, static_cast<std::uint8_t>(a.activation));
  }
  nasdqn::TrainerConfig check;
  const bool checked = searches || fixed;
  if (!to_config(&out, &check).ok() || (checked && check.space.size != space.size)) {
    return NASDQN_FAILED_PRECONDITION;
  }
  if (!checked) {
    *c = out;
    return NASDQN_OK;
  }
  for (std::uint16_t k = 0; k < space.size; ++k) {
    if (check.space.configs[k] != space.configs[k]) return NASDQN_FAILED_PRECONDITION;
  }
  *c = out;
  return NASDQN_OK;
}

}  // namespace

extern "C" {

const char* nasdqn_status_message(int status) {
  switch (status) {
    case NASDQN_OK: return "ok";
    case NASDQN_INVALID_ARGUMENT: return "invalid argument: a value is out of its documented range or a pointer is NULL";
    case NASDQN_NON_FINITE: return "non-finite: NaN or Inf where a finite number is required";
    case NASDQN_CAPACITY_EXCEEDED: return "capacity exceeded: a request is larger than a fixed capacity";
    case NASDQN_BUFFER_TOO_SMALL: return "buffer too small: the storage provided is smaller than required";
    case NASDQN_CORRUPT_DATA: return "corrupt data: a blob failed validation (magic, length, CRC or a value)";
    case NASDQN_VERSION_MISMATCH: return "version mismatch: a blob of another format version";
    case NASDQN_FAILED_PRECONDITION: return "failed precondition: the object is not in a state that allows the call";
    case NASDQN_INVALID_OBSERVATION:
      return "invalid observation: NaN, Inf or a value outside the plant's limits (the safe action was returned)";
    case NASDQN_DIVERGED: return "diverged: training met a NaN or Inf and stopped; do not deploy its networks";
    default: return "unknown nasdqn status code";
  }
}

int nasdqn_param_count(const nasdqn_arch* arch, size_t* count) {
  nasdqn::ArchConfig a;
  if (count == nullptr || !to_arch(arch, &a)) return kNull;
  *count = nasdqn::param_count(a);
  return NASDQN_OK;
}

// --- inference --------------------------------------------------------------

int nasdqn_policy_storage_bytes(const nasdqn_arch* arch, size_t* bytes) {
  nasdqn::ArchConfig a;
  if (bytes == nullptr || !to_arch(arch, &a)) return kNull;
  *bytes = kPadding + kPolicyHandleBytes + nasdqn::policy_storage_bytes(a);
  return NASDQN_OK;
}

int nasdqn_policy_flash_storage_bytes(const nasdqn_arch* arch, size_t* bytes) {
  nasdqn::ArchConfig a;
  if (bytes == nullptr || !to_arch(arch, &a)) return kNull;
  *bytes = kPadding + kPolicyHandleBytes + nasdqn::policy_scratch_bytes(a);
  return NASDQN_OK;
}

int nasdqn_policy_blob_info(const uint8_t* blob, size_t blob_size, nasdqn_arch* arch, size_t* storage_bytes) {
  if (blob == nullptr) return kNull;
  nasdqn::ArchConfig a;
  const Status s = nasdqn::policy_blob_arch(blob, blob_size, &a);
  if (!s.ok()) return code(s);
  if (arch != nullptr) *arch = from_arch(a);
  if (storage_bytes != nullptr) *storage_bytes = kPadding + kPolicyHandleBytes + nasdqn::policy_storage_bytes(a);
  return NASDQN_OK;
}

int nasdqn_policy_init_blob(void* storage, size_t storage_bytes, const uint8_t* blob, size_t blob_size,
                            nasdqn_policy** out) {
  if (out == nullptr) return kNull;
  // A failed init leaves no handle behind that a caller could still use.
  *out = nullptr;
  if (storage == nullptr || blob == nullptr) return kNull;
  std::size_t left = 0;
  unsigned char* base = aligned_start(storage, storage_bytes, &left);
  if (base == nullptr || left < kPolicyHandleBytes) {
    // Validate first so that a bad blob is reported as such.
    nasdqn::ArchConfig a;
    const Status s = nasdqn::policy_blob_arch(blob, blob_size, &a);
    return s.ok() ? NASDQN_BUFFER_TOO_SMALL : code(s);
  }
  nasdqn::Policy p;
  const Status s =
      nasdqn::policy_init_from_blob(&p, blob, blob_size, base + kPolicyHandleBytes, left - kPolicyHandleBytes);
  if (!s.ok()) return code(s);
  nasdqn_policy* h = new (base) nasdqn_policy();
  h->policy = p;
  *out = h;
  return NASDQN_OK;
}

int nasdqn_policy_init_flash(void* storage, size_t storage_bytes, const nasdqn_arch* arch, const float* params,
                             size_t param_count, nasdqn_policy** out) {
  if (out == nullptr) return kNull;
  *out = nullptr;
  nasdqn::ArchConfig a;
  if (storage == nullptr || !to_arch(arch, &a)) return kNull;
  std::size_t left = 0;
  unsigned char* base = aligned_start(storage, storage_bytes, &left);
  if (base == nullptr || left < kPolicyHandleBytes) return NASDQN_BUFFER_TOO_SMALL;
  nasdqn::Policy p;
  const Status s = nasdqn::policy_init(&p, a, params, param_count, base + kPolicyHandleBytes, left - kPolicyHandleBytes);
  if (!s.ok()) return code(s);
  nasdqn_policy* h = new (base) nasdqn_policy();
  h->policy = p;
  *out = h;
  return NASDQN_OK;
}

int nasdqn_policy_act(nasdqn_policy* policy, const float* observation, uint32_t* action, float* q_out) {
  if (policy == nullptr) {
    // The refusal policy_act_checked gives, for the one argument it cannot see.
    if (action != nullptr) *action = NASDQN_SAFE_ACTION;
    refused_q(q_out);
    return kNull;
  }
  return code(nasdqn::policy_act_checked(policy->policy, observation, action, q_out));
}

int nasdqn_policy_set_observation_limits(nasdqn_policy* policy, float max_speed, float tolerance) {
  if (policy == nullptr) return kNull;
  return code(nasdqn::policy_set_observation_limits(policy->policy, nasdqn::ObservationLimits{max_speed, tolerance}));
}

int nasdqn_policy_observation_limits(const nasdqn_policy* policy, float* max_speed, float* tolerance) {
  if (policy == nullptr || max_speed == nullptr || tolerance == nullptr) return kNull;
  *max_speed = policy->policy.limits.max_speed;
  *tolerance = policy->policy.limits.tolerance;
  return NASDQN_OK;
}

int nasdqn_policy_arch(const nasdqn_policy* policy, nasdqn_arch* arch) {
  if (policy == nullptr || arch == nullptr) return kNull;
  *arch = from_arch(policy->policy.net.arch);
  return NASDQN_OK;
}

int nasdqn_policy_plant(const nasdqn_policy* policy, uint32_t* plant, const char** name) {
  if (policy == nullptr || plant == nullptr) return kNull;
  *plant = static_cast<std::uint32_t>(policy->policy.plant);
  if (name != nullptr) *name = nasdqn::plant_name(policy->policy.plant);
  return NASDQN_OK;
}

int nasdqn_policy_to_blob(const nasdqn_policy* policy, uint8_t* out, size_t capacity, size_t* written) {
  if (policy == nullptr) return kNull;
  return write_blob(policy->policy.net, nullptr, &policy->policy, out, capacity, written);
}

int nasdqn_policy_evaluate(nasdqn_policy* policy, uint64_t seed, uint32_t episodes, nasdqn_eval_result* out) {
  if (policy == nullptr || out == nullptr) return kNull;
  nasdqn::Rng rng = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kEvaluation);
  nasdqn::ReturnStats stats;
  // The policy's own plant, with its default parameters.
  nasdqn::PlantConfig plant;
  plant.kind = policy->policy.plant;
  const Status s = nasdqn::policy_evaluate(policy->policy, plant, rng, episodes, &stats);
  if (!s.ok()) return code(s);
  out->episodes = stats.count;
  out->mean = stats.mean;
  out->std = nasdqn::return_stats_std(stats);
  out->min = stats.min;
  out->max = stats.max;
  return NASDQN_OK;
}

// --- training ---------------------------------------------------------------

int nasdqn_trainer_config_paper(nasdqn_trainer_config* config, uint32_t agent) {
  if (config == nullptr || agent > NASDQN_AGENT_GROW) return kNull;
  nasdqn::TrainerConfig t;
  nasdqn::agent_preset_apply(*nasdqn::agent_preset_find(preset_of_c_agent(agent)), nasdqn::FixedShapes{}, t);
  return from_config(t, config);
}

int nasdqn_trainer_config_mcu(nasdqn_trainer_config* config, uint32_t agent) {
  if (config == nullptr || agent > NASDQN_AGENT_GROW) return kNull;
  // mcu_profile_config takes the preset's index (golden.h's order).
  const int profile_agent = nasdqn::agent_preset_index(preset_of_c_agent(agent));
  return from_config(nasdqn::mcu_profile_config(static_cast<std::uint32_t>(profile_agent)), config);
}

int nasdqn_trainer_config_check(const nasdqn_trainer_config* config, const char** message) {
  nasdqn::TrainerConfig t;
  const Status s = to_config(config, &t);
  if (message != nullptr) *message = s.message;
  return code(s);
}

int nasdqn_trainer_storage_bytes(const nasdqn_trainer_config* config, size_t* bytes) {
  if (bytes == nullptr) return kNull;
  nasdqn::TrainerConfig t;
  Status s = to_config(config, &t);
  std::size_t block = 0;
  if (s.ok()) s = nasdqn::trainer_storage_bytes(t, &block);
  if (!s.ok()) return code(s);
  *bytes = kPadding + kTrainerHandleBytes + block;
  return NASDQN_OK;
}

int nasdqn_trainer_init(void* storage, size_t storage_bytes, const nasdqn_trainer_config* config,
                        nasdqn_trainer** out) {
  if (out == nullptr) return kNull;
  *out = nullptr;
  if (storage == nullptr) return kNull;
  nasdqn::TrainerConfig t;
  Status s = to_config(config, &t);
  std::size_t block = 0;
  if (s.ok()) s = nasdqn::trainer_storage_bytes(t, &block);
  if (!s.ok()) return code(s);
  std::size_t left = 0;
  unsigned char* base = aligned_start(storage, storage_bytes, &left);
  if (base == nullptr || left < kTrainerHandleBytes + block) return NASDQN_BUFFER_TOO_SMALL;
  nasdqn_trainer* h = new (base) nasdqn_trainer();
  s = nasdqn::trainer_init(&h->trainer, t, base + kTrainerHandleBytes, left - kTrainerHandleBytes);
  if (!s.ok()) return code(s);
  *out = h;
  return NASDQN_OK;
}

int nasdqn_trainer_step(nasdqn_trainer* trainer, int* episode_ended) {
  if (episode_ended != nullptr) *episode_ended = 0;
  if (trainer == nullptr) return kNull;
  nasdqn::Trainer& t = trainer->trainer;
  if (nasdqn::trainer_diverged(t)) return NASDQN_DIVERGED;
  if (nasdqn::trainer_finished(t)) return NASDQN_FAILED_PRECONDITION;
  if (!nasdqn::plant_simulated(t.config.plant)) return NASDQN_FAILED_PRECONDITION;  // only act and tell step it
  const nasdqn::StepEvents events = nasdqn::trainer_step(t, nullptr);
  if (events.episode_ended) {
    // G stays in episode_return until the next step starts an episode.
    trainer->last_return = t.episode_return;
    if (episode_ended != nullptr) *episode_ended = 1;
  }
  return events.diverged ? NASDQN_DIVERGED : NASDQN_OK;
}

int nasdqn_trainer_act(nasdqn_trainer* trainer, const float* observation, uint32_t observation_size,
                       uint32_t* action) {
  if (action != nullptr) *action = NASDQN_SAFE_ACTION;
  if (trainer == nullptr || action == nullptr) return kNull;
  nasdqn::Trainer& t = trainer->trainer;
  if (nasdqn::trainer_diverged(t)) return NASDQN_DIVERGED;
  std::uint32_t chosen = 0;
  const Status s = nasdqn::trainer_act(t, observation, observation_size, &chosen);
  if (s.ok()) *action = chosen;
  return code(s);
}

int nasdqn_trainer_tell(nasdqn_trainer* trainer, float reward, const float* next_observation,
                        uint32_t observation_size, int terminated, int truncated, int* episode_ended) {
  if (episode_ended != nullptr) *episode_ended = 0;
  if (trainer == nullptr) return kNull;
  if ((terminated != 0 && terminated != 1) || (truncated != 0 && truncated != 1)) return kNull;
  nasdqn::Trainer& t = trainer->trainer;
  if (nasdqn::trainer_diverged(t)) return NASDQN_DIVERGED;
  nasdqn::StepEvents events;
  const Status s = nasdqn::trainer_tell(t, reward, next_observation, observation_size, terminated == 1,
                                        truncated == 1, nullptr, &events);
  if (!s.ok()) return code(s);
  if (events.episode_ended) {
    trainer->last_return = t.episode_return;
    if (episode_ended != nullptr) *episode_ended = 1;
  }
  return events.diverged ? NASDQN_DIVERGED : NASDQN_OK;
}

int nasdqn_trainer_progress_get(const nasdqn_trainer* trainer, nasdqn_trainer_progress* out) {
  if (trainer == nullptr || out == nullptr) return kNull;
  const nasdqn::Trainer& t = trainer->trainer;
  out->episodes_done = t.episodes_done;
  out->total_episodes = t.config.total_episodes;
  out->finished = nasdqn::trainer_finished(t) ? 1 : 0;
  out->last_return = trainer->last_return;
  out->total_steps = t.total_steps;
  out->arch_updates = t.arch_updates;
  out->switches = t.switches;
  out->arch = from_arch(nasdqn::trainer_current_arch(t));
  out->diverged_episode = nasdqn::trainer_diverged(t) ? t.divergence.episode : 0u;
  return NASDQN_OK;
}

int nasdqn_trainer_q_values(nasdqn_trainer* trainer, const float* observation, float* q_out) {
  if (trainer == nullptr || observation == nullptr || q_out == nullptr) {
    refused_q(q_out);
    return kNull;
  }
  nasdqn::Trainer& t = trainer->trainer;
  // The deployable network, as the blob below exports it (nasdqn.h), as a
  // policy of the trainer's plant: that plant sets what a valid reading is.
  nasdqn::Policy p;
  p.net = nasdqn::trainer_trained_network(t);
  p.scratch_a = t.work.scratch_a;
  p.scratch_b = t.work.scratch_b;
  p.plant = t.config.plant.kind;
  p.limits = nasdqn::observation_limits_for(t.config.plant.pendulum);
  p.box = nasdqn::observation_box_of(t.config.plant);
  p.safe_action = nasdqn::plant_spec(t.config.plant).safe_action;
  std::uint32_t action = 0;
  const Status s = nasdqn::policy_act_checked(p, observation, &action, q_out);
  return code(s);
}

int nasdqn_trainer_policy_blob(const nasdqn_trainer* trainer, uint8_t* out, size_t capacity, size_t* written) {
  if (trainer == nullptr) return kNull;
  return write_blob(nasdqn::trainer_trained_network(trainer->trainer), &trainer->trainer.config.plant, nullptr, out,
                    capacity, written);
}

}  // extern "C"
