#include "nasdqn/checkpoint.h"

#include "bytes.h"
#include "checkpoint_io.h"
#include "agent_table.h"
#include "checks.h"
#include "nasdqn/config_fields.h"

namespace nasdqn {
namespace {

constexpr std::uint8_t kMagic[8] = {'N', 'D', 'Q', 'N', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8;
// A stored transition: state, next state, reward (floats), action, end.
constexpr std::size_t transition_bytes(std::uint32_t observation_size) {
  return (2u * static_cast<std::size_t>(observation_size) + 1u) * 4u + 2u;
}

// A list of shapes (a search space, a ladder): its count, checked against
// the list's capacity at once, then each shape.
template <typename IO>
void io_shapes(IO& io, ArchConfig* shapes, std::uint16_t& size, std::uint16_t capacity) {
  io.u16(size);
  if (size > capacity) {
    io.fail();
    size = 0;
  }
  for (std::uint16_t k = 0; k < size; ++k) io_arch(io, shapes[k]);
}

// The configuration block: every stored field of the field table, in its
// order (nasdqn/config_fields.h).
template <typename IO>
void io_config(IO& io, TrainerConfig& c) {
  std::size_t count = 0;
  const ConfigField* fields = config_fields(&count);
  for (std::size_t k = 0; k < count; ++k) {
    const ConfigField& f = fields[k];
    if (!f.stored) continue;
    switch (f.type) {
      case FieldType::kF32: io.f32(field_f32(f, c)); break;
      case FieldType::kU32: io.u32(field_u32(f, c)); break;
      case FieldType::kU64: io.u64(field_u64(f, c)); break;
      case FieldType::kBool: io.boolean(field_bool(f, c)); break;
      case FieldType::kEnum: io.u8(field_enum(f, c)); break;
      case FieldType::kArch: io_arch(io, *static_cast<ArchConfig*>(f.at(c))); break;
      case FieldType::kSpace: {
        SearchSpace& space = *static_cast<SearchSpace*>(f.at(c));
        io_shapes(io, space.configs, space.size, kMaxSearchSpace);
        break;
      }
      case FieldType::kLadder: {
        ArchLadder& ladder = *static_cast<ArchLadder*>(f.at(c));
        io_shapes(io, ladder.rungs, ladder.size, kMaxLadderRungs);
        break;
      }
      case FieldType::kObservationList: {
        float* values = static_cast<float*>(f.at(c));
        for (std::uint32_t d = 0; d < kMaxObservationSize; ++d) io.f32(values[d]);
        break;
      }
      case FieldType::kSpaceLayers:
      case FieldType::kSpaceUnits:
      case FieldType::kSpaceActivations: break;  // views, never stored
    }
  }
}

template <typename IO>
void io_rng(IO& io, Rng& r) {
  for (std::uint32_t& w : r.s) io.u32(w);
}

void agent_state_io(WriteIO& io, Trainer& t) { agent_checkpoint_ops(t.config.agent).write_state(t, io.w); }
void agent_state_io(ReadIO& io, Trainer& t) { agent_checkpoint_ops(t.config.agent).read_state(t, io.r); }

// The scalar state. Loops are bounded by the trainer's own (validated)
// search-space size; the one count read from the data is checked at once.
template <typename IO>
void io_state(IO& io, Trainer& t) {
  io.u16(t.current);
  Controller& ctl = t.controller;
  io.f32(ctl.epsilon);
  io.u32(ctl.score_updates);
  for (std::uint16_t k = 0; k < ctl.space_size; ++k) {
    ScoreEntry& s = ctl.scores[k];
    io.u32(s.evaluations);
    io.f32(s.latest);
    io.f32(s.sum);
    io.f32(s.best);
  }
  io.u32(ctl.best_count);
  if (ctl.best_count > ctl.config.top_k) {
    io.fail();
    ctl.best_count = 0;
  }
  for (std::uint32_t k = 0; k < ctl.best_count; ++k) {
    io.u16(ctl.best_index[k]);
    io.f32(ctl.best_score[k]);
  }
  io_rng(io, t.env_rng);
  io_rng(io, t.explore_rng);
  io_rng(io, t.replay_rng);
  io_rng(io, t.init_rng);
  io_rng(io, t.controller_rng);
  io_rng(io, t.distill_rng);
  // The built-in plant's state: state_size floats, then its step count.
  for (std::uint32_t k = 0; k < plant_spec(t.config.plant).state_size; ++k) io.f32(t.plant.x[k]);
  io.u32(t.plant.t);
  for (float& o : t.observation) io.f32(o);
  io.f32(t.epsilon);
  io.u32(t.episodes_done);
  io.u32(t.episode_step);
  io.u32(t.episode_updates);
  io.f32(t.episode_loss_sum);
  io.f32(t.episode_return);
  io.u64(t.total_steps);
  io.u64(t.total_updates);
  io.f32(t.interval_return_sum);
  io.u32(t.interval_episodes);
  io.u32(t.arch_updates);
  io.u32(t.switches);
  io.boolean(t.deploy_previous);
  io.u16(t.previous_index);
  // The agent's own state (its networks follow the weights).
  agent_state_io(io, t);
  // The learner's Adam: its bias correction (its moments follow the weights).
  if (t.config.dqn.optimizer == DqnOptimizer::kAdam) {
    io.f32(t.adam.beta1_power);
    io.f32(t.adam.beta2_power);
  }
}

// Floats of the learner's Adam moments in a state (m then v of the online
// network; 0 under SGD).
std::size_t adam_param_count(const Trainer& t) {
  if (t.config.dqn.optimizer != DqnOptimizer::kAdam) return 0;
  return 2u * param_count(t.space.configs[t.current]);
}

template <typename IO>
void io_transition(IO& io, Transition& tr, std::uint32_t observation_size) {
  for (std::uint32_t d = 0; d < observation_size; ++d) io.f32(tr.state[d]);
  for (std::uint32_t d = 0; d < observation_size; ++d) io.f32(tr.next_state[d]);
  io.f32(tr.reward);
  io.u8(tr.action);
  // 0 continues, 1 terminated, 2 truncated. Files written before the
  // distinction was kept hold 1 for "no bootstrap", which reads as
  // terminated: the learner does with them exactly what it did.
  std::uint8_t end = static_cast<std::uint8_t>(tr.end);
  io.u8(end);
  tr.end = static_cast<TransitionEnd>(end);
}

// Stored dimensions: redundant with the configuration, but they let a loader
// reject a checkpoint of another shape with a precise message, and they
// frame the variable-length parts.
struct Dims {
  std::uint32_t max_params = 0;
  std::uint32_t replay_capacity = 0;
  std::uint32_t space_size = 0;
  std::uint32_t current_params = 0;
  std::uint32_t replay_size = 0;
};

template <typename IO>
void io_dims(IO& io, Dims& d) {
  io.u32(d.max_params);
  io.u32(d.replay_capacity);
  io.u32(d.space_size);
  io.u32(d.current_params);
  io.u32(d.replay_size);
}

Dims dims_of(const Trainer& t) {
  Dims d;
  d.max_params = static_cast<std::uint32_t>(t.footprint.max_params);
  d.replay_capacity = t.replay.capacity;
  d.space_size = t.space.size;
  d.current_params = static_cast<std::uint32_t>(param_count(t.online.arch));
  d.replay_size = t.replay.size;
  return d;
}

// Compares the fields it is given with the next bytes of `r`, as WriteIO
// would write them: a configuration against a stored one, without a copy.
struct CompareIO {
  ByteReader r;
  bool differs = false;
  template <typename Write>
  void compare(Write write) {
    std::uint8_t bytes[8];
    ByteWriter w{bytes, 0};
    write(w);
    for (std::size_t k = 0; k < w.pos; ++k) {
      if (!r.can_read(1) || r.u8() != bytes[k]) differs = true;
    }
  }
  void u8(std::uint8_t& v) { compare([&](ByteWriter& w) { w.u8(v); }); }
  void u16(std::uint16_t& v) { compare([&](ByteWriter& w) { w.u16(v); }); }
  void u32(std::uint32_t& v) { compare([&](ByteWriter& w) { w.u32(v); }); }
  void u64(std::uint64_t& v) { compare([&](ByteWriter& w) { w.u64(v); }); }
  void f32(float& v) { compare([&](ByteWriter& w) { w.f32(v); }); }
  void boolean(bool& v) { compare([&](ByteWriter& w) { w.boolean(v); }); }
  void fail() { differs = true; }
};

// The payload starts with the field table's fingerprint: a build whose
// table lists other fields refuses the checkpoint by name instead of
// misreading its configuration.
Status check_fingerprint(ByteReader& r) {
  const std::uint64_t stored = r.u64();
  if (r.failed) return make_error(StatusCode::kCorruptData, "checkpoint configuration is truncated");
  if (stored != config_fields_fingerprint()) {
    return make_error(StatusCode::kVersionMismatch,
                      "checkpoint was written by a build with other configuration fields (its field table "
                      "differs from this build's): rerun from the start");
  }
  return ok_status();
}

// Writes the payload (or counts it when w.out is null).
void write_payload(const Trainer& t, ByteWriter& w) {
  WriteIO io{w};
  io.w.u64(config_fields_fingerprint());
  TrainerConfig config = t.config;
  io_config(io, config);
  Dims dims = dims_of(t);
  io_dims(io, dims);
  Trainer& mut = const_cast<Trainer&>(t);  // WriteIO only reads through the references
  io_state(io, mut);
  // The agent's networks: online and target (and a finished run's
  // deployed one, grow's kept ones), or every race candidate.
  agent_checkpoint_ops(t.config.agent).write_params(t, io.w);
  const std::size_t moments = adam_param_count(t) / 2u;
  for (std::size_t k = 0; k < moments; ++k) io.w.f32(t.adam.m[k]);
  for (std::size_t k = 0; k < moments; ++k) io.w.f32(t.adam.v[k]);
  for (std::uint32_t i = 0; i < t.replay.size; ++i) {
    Transition tr = replay_copy(t.replay, i);
    io_transition(io, tr, t.replay.observation_size);
  }
  w = io.w;
}

void put_u32_le(std::uint8_t* p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

std::uint32_t get_u32_le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// Validates magic, version, length and CRC; yields the payload span.
Status open_frame(const std::uint8_t* data, std::size_t size, ByteReader* payload) {
  if (data == nullptr || size < kHeaderBytes + 4) {
    return make_error(StatusCode::kCorruptData, "checkpoint is truncated (shorter than its header)");
  }
  for (int k = 0; k < 8; ++k) {
    if (data[k] != kMagic[k]) return make_error(StatusCode::kCorruptData, "not a nasdqn checkpoint (bad magic)");
  }
  ByteReader h{data + 8, kHeaderBytes - 8, 0, false};
  const std::uint32_t version = h.u32();
  const std::uint32_t reserved = h.u32();
  const std::uint64_t length = h.u64();
  if (version != kCheckpointVersion) {
    // Version 1 (before the transfer modes) lacks the transfer configuration
    // and the distillation stream, version 2 the grow and deploy
    // configuration, version 3 the race and select configuration, version
    // 4 dqn.finite_check_every and the episode's loss, version 5 the plant:
    // resuming any of them would guess them. Version 6 holds the same
    // fields in another order; reading it would take a second list of them.
    return make_error(StatusCode::kVersionMismatch,
                      version == 1u   ? "checkpoint format version 1 is not supported (this build reads version 8; "
                                        "version 1 predates the transfer modes: rerun from the start)"
                      : version == 2u ? "checkpoint format version 2 is not supported (this build reads version 8; "
                                        "version 2 predates the grow agent: rerun from the start)"
                      : version == 3u ? "checkpoint format version 3 is not supported (this build reads version 8; "
                                        "version 3 predates the race agent: rerun from the start)"
                      : version == 4u ? "checkpoint format version 4 is not supported (this build reads version 8; "
                                        "version 4 predates the divergence check: rerun from the start)"
                      : version == 5u ? "checkpoint format version 5 is not supported (this build reads version 8; "
                                        "version 5 predates the plant in the configuration: rerun from the start)"
                      : version == 6u ? "checkpoint format version 6 is not supported (this build reads version 8; "
                                        "version 6 orders its configuration before the field table: rerun from the "
                                        "start)"
                      : version == 7u ? "checkpoint format version 7 is not supported (this build reads version 8; "
                                        "version 7 predates the field table's fingerprint: rerun from the start)"
                                      : "checkpoint format version is not supported (this build reads version 8)");
  }
  if (reserved != 0u) return make_error(StatusCode::kCorruptData, "checkpoint header reserved field is not 0");
  if (length != size - kHeaderBytes - 4) {
    return make_error(StatusCode::kCorruptData,
                      length > size - kHeaderBytes - 4 ? "checkpoint is truncated"
                                                       : "checkpoint length does not match its header");
  }
  const std::uint32_t stored_crc = get_u32_le(data + size - 4);
  if (crc32(data, size - 4) != stored_crc) {
    return make_error(StatusCode::kCorruptData, "checkpoint CRC-32 mismatch (corrupted data)");
  }
  *payload = ByteReader{data + kHeaderBytes, static_cast<std::size_t>(length), 0, false};
  return ok_status();
}

// Range checks of the scalar state read from a checkpoint (the CRC guards
// against accidents, these against a well-formed but impossible state).
Status validate_state(const Trainer& s, const TrainerConfig& c) {
  const char* bad = nullptr;
  if (s.current >= s.space.size) bad = "checkpoint current architecture is outside the search space";
  else if (!(s.controller.epsilon >= 0.0f && s.controller.epsilon <= 1.0f)) bad = "checkpoint controller epsilon is out of range";
  else if (!(s.epsilon >= 0.0f && s.epsilon <= 1.0f)) bad = "checkpoint epsilon is out of range";
  else if (!plant_check_state(c.plant, s.plant).ok())
    bad = "checkpoint plant state is not a valid state";
  // An external plant's steps are counted by its caller alone.
  else if (s.episode_step >= plant_spec(c.plant).horizon ||
           (s.episode_step != 0u && plant_simulated(c.plant) && s.plant.t != s.episode_step))
    bad = "checkpoint episode step is out of range";
  else if (s.episodes_done > c.total_episodes) bad = "checkpoint episode count exceeds the run's total";
  else if (s.interval_episodes >= trainer_interval_episodes(c)) bad = "checkpoint interval counter is out of range";
  else if (s.total_updates > s.total_steps) bad = "checkpoint counts more updates than steps";
  else if (c.dqn.optimizer == DqnOptimizer::kAdam &&
           !(s.adam.beta1_power >= 0.0f && s.adam.beta1_power <= 1.0f && s.adam.beta2_power >= 0.0f &&
             s.adam.beta2_power <= 1.0f))  // beta^t underflows to 0 in a long run
    bad = "checkpoint Adam bias correction is out of range";
  if (bad == nullptr && s.deploy_previous &&
      (s.previous_index >= s.space.size || s.previous_index == s.current || s.episodes_done != c.total_episodes))
    bad = "checkpoint deployed network is not a finished run's previous architecture";
  for (std::uint32_t k = 0; bad == nullptr && k < s.controller.best_count; ++k) {
    if (s.controller.best_index[k] >= s.space.size) bad = "checkpoint C_best names a configuration outside the space";
  }
  if (bad == nullptr) bad = agent_checkpoint_ops(c.agent).check_state(s);
  for (float o : s.observation) {
    if (bad == nullptr && !is_finite(o)) bad = "checkpoint observation is not finite";
  }
  // xoshiro128** never reaches the all-zero state, and from it every draw is
  // 0: rejection loops (bounded integers, normals) would never end.
  const Rng* const streams[] = {&s.env_rng,  &s.explore_rng,     &s.replay_rng,
                                &s.init_rng, &s.controller_rng, &s.distill_rng};
  for (const Rng* r : streams) {
    if (bad == nullptr && (r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0u) bad = "checkpoint PRNG state is all zero (invalid)";
  }
  if (bad != nullptr) return make_error(StatusCode::kCorruptData, bad);
  return ok_status();
}

}  // namespace

Status checkpoint_capacity(const TrainerConfig& config, std::size_t* bytes) {
  TrainerFootprint fp;
  NASDQN_RETURN_IF_ERROR(trainer_footprint(config, &fp));
  // Upper bound: the configuration, the dims, a full controller, the largest
  // network three times (online, target, a finished run's deployed one)
  // and a full ring.
  Trainer probe;
  probe.config = config;
  {
    // The agent's state, constructed and sized as init would (nothing is
    // carved: a measuring arena).
    Arena measure;
    TrainerFootprint unused;
    probe.space = trainer_space(config);
    agent_ops(config.agent).carve(config, probe.space, plant_spec(config.plant).state_size, measure, probe.grow,
                                  probe.race, unused);
  }
  probe.controller.space_size = probe.space.size;
  probe.controller.config = config.controller;
  probe.controller.best_count = config.controller.top_k;
  ByteWriter w;
  {
    WriteIO io{w};
    io.w.u64(config_fields_fingerprint());
    TrainerConfig c = config;
    io_config(io, c);
    Dims d;
    io_dims(io, d);
    io_state(io, probe);
    w = io.w;
  }
  // The agent's networks: online, target and a deployed one, grow's kept
  // ones, a race's candidates.
  std::size_t kept = agent_checkpoint_ops(config.agent).capacity_params(config, fp.max_params);
  // The learner's Adam its two moments.
  if (config.dqn.optimizer == DqnOptimizer::kAdam) kept += 2u * fp.max_params;
  *bytes = kHeaderBytes + w.pos + kept * 4u +
           static_cast<std::size_t>(config.dqn.replay_capacity) * transition_bytes(plant_spec(config.plant).observation_size) +
           4u;
  return ok_status();
}

std::size_t checkpoint_size(const Trainer& t) {
  ByteWriter w;
  write_payload(t, w);
  return kHeaderBytes + w.pos + 4u;
}

Status checkpoint_save(const Trainer& t, std::uint8_t* out, std::size_t capacity, std::size_t* written) {
  // A diverged trainer's state holds the NaN or Inf that stopped it: a
  // checkpoint of it could only be resumed into the same failure, so the
  // last one saved before stays the one to keep.
  if (trainer_diverged(t)) {
    return make_error(StatusCode::kFailedPrecondition,
                      "the trainer diverged (a non-finite value in its state); not saving it over a finite checkpoint");
  }
  // Between an act and its tell the trainer holds an action whose result
  // only the caller's plant knows; a checkpoint is a state between steps.
  if (t.awaiting_tell) {
    return make_error(StatusCode::kFailedPrecondition,
                      "an action awaits its trainer_tell; save before trainer_act or after trainer_tell");
  }
  const std::size_t total = checkpoint_size(t);
  if (out == nullptr || capacity < total) {
    return make_error(StatusCode::kBufferTooSmall, "checkpoint buffer is smaller than checkpoint_size()");
  }
  ByteWriter w{out, 0};
  w.bytes(kMagic, 8);
  w.u32(kCheckpointVersion);
  w.u32(0);
  w.u64(static_cast<std::uint64_t>(total - kHeaderBytes - 4u));
  write_payload(t, w);
  put_u32_le(out + w.pos, crc32(out, w.pos));
  *written = w.pos + 4u;
  return ok_status();
}

Status checkpoint_read_config(const std::uint8_t* data, std::size_t size, TrainerConfig* config) {
  ByteReader payload;
  NASDQN_RETURN_IF_ERROR(open_frame(data, size, &payload));
  NASDQN_RETURN_IF_ERROR(check_fingerprint(payload));
  ReadIO io{payload};
  TrainerConfig c;
  io_config(io, c);
  if (io.r.failed) return make_error(StatusCode::kCorruptData, "checkpoint configuration is truncated");
  NASDQN_RETURN_IF_ERROR(trainer_config_validate(c));
  *config = c;
  return ok_status();
}

Status checkpoint_load(Trainer& trainer, const std::uint8_t* data, std::size_t size) {
  if (trainer.online.params == nullptr) {
    return make_error(StatusCode::kFailedPrecondition, "trainer is not initialised (call trainer_init first)");
  }
  ByteReader payload;
  NASDQN_RETURN_IF_ERROR(open_frame(data, size, &payload));

  // 1. The configuration must be the trainer's, byte for byte.
  NASDQN_RETURN_IF_ERROR(check_fingerprint(payload));
  ReadIO io{payload};
  {
    TrainerConfig stored;
    ReadIO length{io.r};
    io_config(length, stored);
    if (length.r.failed) return make_error(StatusCode::kCorruptData, "checkpoint configuration is truncated");
    CompareIO same{io.r};
    TrainerConfig mine = trainer.config;
    io_config(same, mine);
    if (same.differs || same.r.pos != length.r.pos) {
      return make_error(StatusCode::kInvalidArgument, "checkpoint was made with another configuration or seed");
    }
    io.r = length.r;
  }

  // 2. Dimensions.
  Dims dims;
  io_dims(io, dims);
  const Dims have = dims_of(trainer);
  if (io.r.failed) return make_error(StatusCode::kCorruptData, "checkpoint dimensions are truncated");
  if (dims.max_params != have.max_params || dims.replay_capacity != have.replay_capacity ||
      dims.space_size != have.space_size) {
    return make_error(StatusCode::kInvalidArgument, "checkpoint dimensions differ from the trainer's");
  }
  if (dims.replay_size > dims.replay_capacity) {
    return make_error(StatusCode::kCorruptData, "checkpoint replay size exceeds its capacity");
  }

  // 3. Scalar state into a staged copy; the trainer is not touched yet.
  Trainer staged = trainer;
  io_state(io, staged);
  if (io.r.failed) return make_error(StatusCode::kCorruptData, "checkpoint state is truncated or malformed");
  NASDQN_RETURN_IF_ERROR(validate_state(staged, trainer.config));
  const ArchConfig arch = staged.space.configs[staged.current];
  if (param_count(arch) != dims.current_params) {
    return make_error(StatusCode::kCorruptData, "checkpoint weight count does not match its architecture");
  }

  // 4. Variable-length parts: weights, then the ring; exact length, and
  // every transition's action and flag in range.
  const std::size_t weights_at = io.r.pos;
  const AgentCheckpointOps& agent = agent_checkpoint_ops(staged.config.agent);
  const std::size_t own_count = agent.stored_params(staged);
  // A non-finite weight or transition value is refused: a trainer that
  // loaded it would only report, at its first step, a divergence that came
  // with the file. checkpoint_save refuses a trainer once it is known to
  // have diverged, so such a file is damaged, edited, or saved between two
  // of the divergence scans (dqn.finite_check_every > 1).
  const std::size_t adam_count = adam_param_count(staged);
  const std::size_t weight_count = own_count + adam_count;
  if (!io.r.skip(weight_count * 4u)) {
    return make_error(StatusCode::kCorruptData, "checkpoint weights are truncated");
  }
  {
    ByteReader scan{payload.data, payload.size, weights_at, false};
    for (std::size_t k = 0; k < weight_count; ++k) {
      if (!is_finite(scan.f32())) return make_error(StatusCode::kCorruptData, "checkpoint holds a non-finite network parameter");
    }
  }
  const std::size_t replay_at_pos = io.r.pos;
  for (std::uint32_t i = 0; i < dims.replay_size; ++i) {
    Transition tr;
    io_transition(io, tr, trainer.replay.observation_size);
    if (io.r.failed) return make_error(StatusCode::kCorruptData, "checkpoint replay contents are truncated");
    if (tr.action >= arch.outputs || static_cast<std::uint8_t>(tr.end) >= kTransitionEndCount) {
      return make_error(StatusCode::kCorruptData, "checkpoint replay holds an invalid transition");
    }
    bool finite = is_finite(tr.reward);
    for (std::size_t k = 0; k < trainer.replay.observation_size; ++k) {
      finite = finite && is_finite(tr.state[k]) && is_finite(tr.next_state[k]);
    }
    if (!finite) return make_error(StatusCode::kCorruptData, "checkpoint replay holds a non-finite transition");
  }
  if (io.r.pos != io.r.size) return make_error(StatusCode::kCorruptData, "checkpoint has trailing bytes");

  // 5. Everything checked: apply, the agent's networks where the trainer
  // keeps them (the acting one in pool slot 0, a race's in their slots).
  ByteReader w{payload.data, payload.size, weights_at, false};
  agent.read_params(staged, arch, w);
  for (std::size_t k = 0; k < adam_count / 2u; ++k) staged.adam.m[k] = w.f32();
  for (std::size_t k = 0; k < adam_count / 2u; ++k) staged.adam.v[k] = w.f32();
  ReadIO ring{ByteReader{payload.data, payload.size, replay_at_pos, false}};
  staged.replay.size = dims.replay_size;
  staged.replay.head = dims.replay_size == staged.replay.capacity ? 0u : dims.replay_size;
  for (std::uint32_t i = 0; i < dims.replay_size; ++i) {
    Transition tr;
    io_transition(ring, tr, staged.replay.observation_size);
    replay_overwrite(staged.replay, i, tr);
  }
  // Every checkpoint is of a finite trainer, so loading one into a trainer
  // that diverged since (the way back to its last good state) clears the
  // divergence with the rest of the state.
  staged.divergence = Divergence{};
  trainer = staged;
  return ok_status();
}

}  // namespace nasdqn
