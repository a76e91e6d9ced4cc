// Whole-state checkpoints: resume equivalence bit for bit, byte-identical
// round trips, and every damaged checkpoint refused without touching the
// trainer.
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/hash.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {
struct Recorder {
  Hasher episodes, decisions;
  std::uint32_t decision_count = 0;
};

TrainerSink recording_sink(Recorder& r) {
  TrainerSink s;
  s.context = &r;
  s.on_episode = [](void* c, const EpisodeRecord& e) { hash_episode(static_cast<Recorder*>(c)->episodes, e); };
  s.on_decision = [](void* c, const DecisionRecord& d) {
    Recorder& rec = *static_cast<Recorder*>(c);
    hash_decision(rec.decisions, d);
    rec.decision_count += 1;
  };
  return s;
}

std::vector<std::uint8_t> save(const Trainer& t) {
  std::vector<std::uint8_t> bytes(checkpoint_size(t));
  std::size_t written = 0;
  REQUIRE(checkpoint_save(t, bytes.data(), bytes.size(), &written).ok());
  REQUIRE(written == bytes.size());
  return bytes;
}

std::uint64_t weights_hash(const Trainer& t) {
  Hasher h;
  hash_mlp(h, t.online);
  hash_mlp(h, t.target);
  return h.state;
}

// A configuration small enough for exhaustive corruption tests.
TrainerConfig tiny(AgentKind agent) {
  TrainerConfig c = golden_config(0);
  c.agent = agent;
  c.fixed_arch = ArchConfig{1, 4, Activation::kTanh};
  constexpr std::uint16_t kLayers[] = {1, 2};
  constexpr std::uint16_t kUnits[] = {3, 5};
  constexpr Activation kActs[] = {Activation::kRelu, Activation::kTanh};
  c.space = cartesian_search_space(kLayers, 2, kUnits, 2, kActs, 2);
  c.plant.pendulum.horizon = 10;
  c.dqn.replay_capacity = 24;
  c.dqn.learning_starts = 8;
  c.dqn.batch_size = 4;
  c.dqn.target_sync_steps = 7;
  c.interval_episodes = 2;
  c.total_episodes = 8;
  c.probe_states = 2;
  c.race.interval_episodes = 2;  // a race evaluates (and nominates) within the first 37 steps
  c.race.eval_episodes = 3;
  return c;
}

// NASDQN_CHECKPOINT_SWEEP=light (tests/CMakeLists.txt sets it outside
// Release builds: -O0, the sanitizers and the emulated cross targets, where
// the full sweeps take most of the suite's minutes) resumes at two of the
// five points and flips one bit of every byte instead of all eight; the
// Release build runs them whole.
bool light_sweep() {
  const char* v = std::getenv("NASDQN_CHECKPOINT_SWEEP");
  return v != nullptr && std::string(v) == "light";
}
}  // namespace

TEST_CASE("resume equivalence: K steps + save + load into a fresh trainer + N-K steps == N steps straight") {
  for (std::uint32_t agent = 0; agent < kGoldenAgentCount; ++agent) {
    const TrainerConfig c = golden_config(agent);
    const std::uint64_t total = static_cast<std::uint64_t>(c.total_episodes) * c.plant.pendulum.horizon;

    TrainerBox straight(c);
    Recorder ref;
    const TrainerSink ref_sink = recording_sink(ref);
    trainer_run(*straight, &ref_sink);

    // K: mid-episode early, right after the first architecture update (end
    // of episode 3), mid-episode after the ring has wrapped and been pruned,
    // and one step before the end.
    const std::uint64_t ks[] = {17, 3 * 40, 3 * 40 + 1, 8 * 40 + 13, total - 1};
    for (std::uint64_t k : ks) {
      if (light_sweep() && k != 3 * 40 && k != 8 * 40 + 13) continue;
      CAPTURE(agent);
      CAPTURE(k);
      TrainerBox first(c);
      Recorder rec;
      const TrainerSink sink = recording_sink(rec);
      for (std::uint64_t s = 0; s < k; ++s) trainer_step(*first, &sink);
      const std::vector<std::uint8_t> bytes = save(*first);

      TrainerBox second(c);
      REQUIRE(checkpoint_load(*second, bytes.data(), bytes.size()).ok());
      CHECK(save(*second) == bytes);  // save -> load -> save: identical bytes
      trainer_run(*second, &sink);
      CHECK(rec.episodes.state == ref.episodes.state);
      CHECK(rec.decisions.state == ref.decisions.state);
      CHECK(rec.decision_count == ref.decision_count);
      CHECK(weights_hash(*second) == weights_hash(*straight));
      CHECK(second->total_steps == straight->total_steps);
    }
  }
}

TEST_CASE("the reported capacity bounds every checkpoint of a run") {
  for (std::uint32_t agent = 0; agent < kGoldenAgentCount; ++agent) {
    const TrainerConfig c = golden_config(agent);
    std::size_t capacity = 0;
    REQUIRE(checkpoint_capacity(c, &capacity).ok());
    TrainerBox t(c);
    while (!trainer_finished(*t)) {
      trainer_run_episode(*t, nullptr);
      CHECK(checkpoint_size(*t) <= capacity);
    }
  }
  std::vector<std::uint8_t> small(16);
  TrainerBox t(golden_config(2));
  std::size_t written = 0;
  CHECK(checkpoint_save(*t, small.data(), small.size(), &written).code == StatusCode::kBufferTooSmall);
}

TEST_CASE("every strict prefix and every single-bit flip is refused, and the trainer is left as it was") {
  for (AgentKind kind : {AgentKind::kNasDqn, AgentKind::kFixed, AgentKind::kRace}) {
    const TrainerConfig c = tiny(kind);
    TrainerBox source(c);
    for (int s = 0; s < 37; ++s) trainer_step(*source, nullptr);  // mid-episode, after updates began
    const std::vector<std::uint8_t> good = save(*source);

    TrainerBox target(c);
    for (int s = 0; s < 5; ++s) trainer_step(*target, nullptr);
    const std::vector<std::uint8_t> before = save(*target);

    std::size_t refused_prefixes = 0;
    for (std::size_t n = 0; n < good.size(); ++n) {
      refused_prefixes += checkpoint_load(*target, good.data(), n).ok() ? 0u : 1u;
    }
    CHECK(refused_prefixes == good.size());

    std::size_t accepted_flips = 0;
    std::vector<std::uint8_t> bad = good;
    const bool light = light_sweep();
    for (std::size_t byte = 0; byte < good.size(); ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        if (light && bit != static_cast<int>(byte % 8u)) continue;
        bad[byte] = static_cast<std::uint8_t>(good[byte] ^ (1u << bit));
        accepted_flips += checkpoint_load(*target, bad.data(), bad.size()).ok() ? 1u : 0u;
        bad[byte] = good[byte];
      }
    }
    CHECK(accepted_flips == 0u);  // CRC-32 detects every single-bit error
    CHECK(save(*target) == before);
    CHECK(checkpoint_load(*target, good.data(), good.size()).ok());
    CHECK(save(*target) == good);
  }
}

TEST_CASE("wrong magic, version, configuration or dimensions are refused with a clear status") {
  const TrainerConfig c = tiny(AgentKind::kNasDqn);
  TrainerBox t(c);
  trainer_run_episode(*t, nullptr);
  const std::vector<std::uint8_t> good = save(*t);
  const std::vector<std::uint8_t> before = save(*t);

  std::vector<std::uint8_t> bad = good;
  bad[0] = 'X';
  CHECK(checkpoint_load(*t, bad.data(), bad.size()).code == StatusCode::kCorruptData);

  // Another version with a valid CRC: refused as another version; the
  // earlier versions (before the transfer modes, grow, race, the
  // divergence check, the plant) by name.
  REQUIRE(kCheckpointVersion == 8u);
  struct Refused {
    std::uint8_t version;
    const char* needle;
  };
  for (const Refused r : {Refused{1, "version 1 predates"}, Refused{2, "version 2 predates"},
                          Refused{3, "version 3 predates the race"}, Refused{4, "version 4 predates the divergence"},
                          Refused{5, "version 5 predates the plant"},
                          Refused{6, "version 6 orders its configuration"},
                          Refused{7, "version 7 predates the field table's fingerprint"}, Refused{9, "reads version 8"}}) {
    CAPTURE(r.version);
    bad = good;
    bad[8] = r.version;
    const std::uint32_t crc = crc32(bad.data(), bad.size() - 4);
    for (int k = 0; k < 4; ++k) bad[bad.size() - 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (8 * k));
    const Status s = checkpoint_load(*t, bad.data(), bad.size());
    CHECK(s.code == StatusCode::kVersionMismatch);
    CHECK(std::string(s.message).find(r.needle) != std::string::npos);
  }

  // A build whose field table lists other fields: refused by the
  // fingerprint that opens the payload (after the 24-byte header), by name,
  // by the load and by the configuration reader alike.
  bad = good;
  bad[24] = static_cast<std::uint8_t>(bad[24] ^ 0x01u);
  const std::uint32_t crc = crc32(bad.data(), bad.size() - 4);
  for (int k = 0; k < 4; ++k) bad[bad.size() - 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (8 * k));
  const Status fields = checkpoint_load(*t, bad.data(), bad.size());
  CHECK(fields.code == StatusCode::kVersionMismatch);
  CHECK(std::string(fields.message).find("other configuration fields") != std::string::npos);
  TrainerConfig other_fields;
  CHECK(checkpoint_read_config(bad.data(), bad.size(), &other_fields).code == StatusCode::kVersionMismatch);

  // Another seed, or another replay capacity: refused by the configuration check.
  TrainerConfig other_seed = c;
  other_seed.seed = 99;
  TrainerBox o(other_seed);
  const Status s1 = checkpoint_load(*o, good.data(), good.size());
  CHECK(s1.code == StatusCode::kInvalidArgument);
  // A distillation setting is part of the configuration too.
  TrainerConfig other_weight = c;
  other_weight.transfer.distill_advantage_weight = 5.0f;
  TrainerBox w(other_weight);
  CHECK(checkpoint_load(*w, good.data(), good.size()).code == StatusCode::kInvalidArgument);
  TrainerConfig other_box = c;
  other_box.transfer.distill_box_fraction = 0.25f;
  TrainerBox b(other_box);
  CHECK(checkpoint_load(*b, good.data(), good.size()).code == StatusCode::kInvalidArgument);
  TrainerConfig other_capacity = c;
  other_capacity.dqn.replay_capacity = 30;
  TrainerBox p(other_capacity);
  CHECK(!checkpoint_load(*p, good.data(), good.size()).ok());
  CHECK(save(*t) == before);

  TrainerConfig read_back;
  REQUIRE(checkpoint_read_config(good.data(), good.size(), &read_back).ok());
  CHECK(read_back.seed == c.seed);
  CHECK(read_back.space.size == c.space.size);
}

TEST_CASE("crc32 known answer") {
  const char* text = "123456789";
  CHECK(crc32(reinterpret_cast<const std::uint8_t*>(text), 9) == 0xCBF43926u);
}

TEST_CASE("a checkpoint whose PRNG state is all zero is refused (its draws would never end)") {
  const TrainerConfig c = tiny(AgentKind::kNasDqn);
  TrainerBox t(c);
  for (int s = 0; s < 15; ++s) trainer_step(*t, nullptr);
  const std::vector<std::uint8_t> before = save(*t);
  Trainer copy = *t;
  copy.explore_rng = Rng{{0u, 0u, 0u, 0u}};
  const std::vector<std::uint8_t> bad = save(copy);  // a valid frame and CRC around a bad state
  const Status s = checkpoint_load(*t, bad.data(), bad.size());
  CHECK(s.code == StatusCode::kCorruptData);
  CHECK(std::string(s.message).find("PRNG") != std::string::npos);
  CHECK(save(*t) == before);
}

TEST_CASE("a checkpoint holding a non-finite weight or transition is refused, and the trainer is left as it was") {
  // checkpoint_save writes no diverged trainer; a NaN or Inf in a valid
  // frame is a damaged or edited file, refused before anything is applied.
  for (const AgentKind agent : {AgentKind::kNasDqn, AgentKind::kRace}) {
    CAPTURE(static_cast<int>(agent));
    TrainerBox t(tiny(agent));
    for (int s = 0; s < 15; ++s) trainer_step(*t, nullptr);
    REQUIRE(t->replay.size > 0u);
    const std::vector<std::uint8_t> before = save(*t);

    float& weight = t->online.params[3];
    const float kept_weight = weight;
    weight = std::numeric_limits<float>::quiet_NaN();
    const std::vector<std::uint8_t> bad_weight = save(*t);
    weight = kept_weight;
    Status s = checkpoint_load(*t, bad_weight.data(), bad_weight.size());
    CHECK(s.code == StatusCode::kCorruptData);
    CHECK(std::string(s.message).find("non-finite network parameter") != std::string::npos);
    CHECK(save(*t) == before);

    // The acting target network's last parameter: for nas the last float
    // of the weights block (online, then target), for race inside it.
    float& last = t->target.params[param_count(t->target.arch) - 1];
    const float kept_last = last;
    last = -std::numeric_limits<float>::infinity();
    const std::vector<std::uint8_t> bad_last = save(*t);
    last = kept_last;
    s = checkpoint_load(*t, bad_last.data(), bad_last.size());
    CHECK(s.code == StatusCode::kCorruptData);
    CHECK(save(*t) == before);

    const Transition kept_transition = replay_copy(t->replay, 0);
    Transition inf_reward = kept_transition;
    inf_reward.reward = std::numeric_limits<float>::infinity();
    replay_overwrite(t->replay, 0, inf_reward);
    const std::vector<std::uint8_t> bad_reward = save(*t);
    replay_overwrite(t->replay, 0, kept_transition);
    s = checkpoint_load(*t, bad_reward.data(), bad_reward.size());
    CHECK(s.code == StatusCode::kCorruptData);
    CHECK(std::string(s.message).find("non-finite transition") != std::string::npos);
    CHECK(save(*t) == before);
  }
}

namespace {
void set_end(ReplayBuffer& replay, std::uint32_t i, TransitionEnd end) {
  Transition t = replay_copy(replay, i);
  t.end = end;
  replay_overwrite(replay, i, t);
}
}  // namespace

TEST_CASE("a transition's end survives a checkpoint (continues, terminated, truncated); any other value is refused") {
  TrainerBox t(tiny(AgentKind::kNasDqn));
  for (int s = 0; s < 15; ++s) trainer_step(*t, nullptr);
  REQUIRE(t->replay.size >= 3u);
  set_end(t->replay, 0, TransitionEnd::kTerminated);
  set_end(t->replay, 1, TransitionEnd::kTruncated);
  set_end(t->replay, 2, TransitionEnd::kContinues);
  const std::vector<std::uint8_t> edited = save(*t);
  TrainerBox u(tiny(AgentKind::kNasDqn));
  REQUIRE(checkpoint_load(*u, edited.data(), edited.size()).ok());
  CHECK(replay_at(u->replay, 0).end == TransitionEnd::kTerminated);
  CHECK(replay_at(u->replay, 1).end == TransitionEnd::kTruncated);
  CHECK(replay_at(u->replay, 2).end == TransitionEnd::kContinues);
  CHECK(save(*u) == edited);

  const std::vector<std::uint8_t> before = save(*u);
  set_end(t->replay, 1, static_cast<TransitionEnd>(kTransitionEndCount));
  const std::vector<std::uint8_t> bad = save(*t);
  const Status s = checkpoint_load(*u, bad.data(), bad.size());
  CHECK(s.code == StatusCode::kCorruptData);
  CHECK(std::string(s.message).find("invalid transition") != std::string::npos);
  CHECK(save(*u) == before);
}

namespace {
// k steps, save, load into a fresh trainer, run to the end: the same
// network and step count as `straight`, and save -> load -> save the same
// bytes.
void check_resume_at(const TrainerConfig& c, std::uint64_t k, const Trainer& straight) {
  CAPTURE(k);
  TrainerBox first(c);
  for (std::uint64_t s = 0; s < k; ++s) trainer_step(*first, nullptr);
  const std::vector<std::uint8_t> bytes = save(*first);
  TrainerBox second(c);
  REQUIRE(checkpoint_load(*second, bytes.data(), bytes.size()).ok());
  CHECK(save(*second) == bytes);
  trainer_run(*second, nullptr);
  CHECK(weights_hash(*second) == weights_hash(straight));
  CHECK(second->total_steps == straight.total_steps);
}
}  // namespace

TEST_CASE("cartpole: resume equivalence at every step of a short run, and a pendulum checkpoint is refused") {
  // Every agent on CartPole, saved after each of its first 60 steps (some
  // mid-episode, some at a fall) and resumed to the end.
  for (std::uint32_t agent = 0; agent < kGoldenAgentCount; ++agent) {
    CAPTURE(agent);
    TrainerConfig c = golden_config(agent, PlantKind::kCartPole);
    c.total_episodes = 6;
    TrainerBox straight(c);
    trainer_run(*straight, nullptr);
    // Light: one mid-run step instead of each of the first 60.
    for (std::uint64_t k = light_sweep() ? 30u : 1u; k <= 60; k += light_sweep() ? 61u : 1u) {
      check_resume_at(c, k, *straight);
    }
  }
  // The configuration names its plant: a pendulum trainer's checkpoint is
  // refused by a cartpole trainer, which is left as it was.
  TrainerBox pendulum(golden_config(3));
  trainer_step(*pendulum, nullptr);
  const std::vector<std::uint8_t> other = save(*pendulum);
  TrainerBox cart(golden_config(3, PlantKind::kCartPole));
  const std::vector<std::uint8_t> before = save(*cart);
  CHECK_FALSE(checkpoint_load(*cart, other.data(), other.size()).ok());
  CHECK(save(*cart) == before);
}

TEST_CASE("dqn.optimizer adam: resumes to the same bits from any step, its moments restart with every new network") {
  // nas (switches), fixed and grow (growths) on both plants; race refuses it.
  for (const std::uint32_t agent : {0u, 3u, 6u}) {
    for (int p = 0; p < kSimulatedPlantCount; ++p) {
      CAPTURE(agent);
      CAPTURE(p);
      TrainerConfig c = golden_config(agent, static_cast<PlantKind>(p));
      c.dqn.optimizer = DqnOptimizer::kAdam;
      TrainerBox straight(c);
      trainer_run(*straight, nullptr);
      TrainerConfig sgd = c;
      sgd.dqn.optimizer = DqnOptimizer::kSgd;
      TrainerBox plain(sgd);
      trainer_run(*plain, nullptr);
      CHECK(weights_hash(*straight) != weights_hash(*plain));  // the option changes the learner
      if (agent == 3u) CHECK(straight->adam.beta1_power < 1.0f);  // nas and grow may end on a new network
      for (const std::uint64_t k : {std::uint64_t{60}, std::uint64_t{125}, std::uint64_t{200}}) {
        if (light_sweep() && k != 125u) continue;  // light: the middle step only
        check_resume_at(c, k, *straight);
      }
    }
  }
  // A switch or a growth starts the new network's moments from zero.
  TrainerConfig nas = golden_config(0);
  nas.dqn.optimizer = DqnOptimizer::kAdam;
  TrainerBox t(nas);
  while (t->switches == 0u) trainer_step(*t, nullptr);
  CHECK(t->adam.beta1_power == 1.0f);
  const std::size_t n = param_count(t->online.arch);
  bool zero = true;
  for (std::size_t k = 0; k < n; ++k) zero = zero && t->adam.m[k] == 0.0f && t->adam.v[k] == 0.0f;
  CHECK(zero);
  // Out-of-range bias correction is refused.
  trainer_step(*t, nullptr);
  const std::vector<std::uint8_t> before = save(*t);
  t->adam.beta2_power = 2.0f;
  const std::vector<std::uint8_t> bad = save(*t);
  t->adam.beta2_power = 0.5f;
  TrainerBox u(nas);
  const Status s = checkpoint_load(*u, bad.data(), bad.size());
  CHECK(s.code == StatusCode::kCorruptData);
  CHECK(std::string(s.message).find("Adam") != std::string::npos);
  REQUIRE(checkpoint_load(*u, before.data(), before.size()).ok());
  TrainerConfig race = golden_config(7);
  race.dqn.optimizer = DqnOptimizer::kAdam;
  const Status refused = trainer_config_validate(race);
  CHECK(refused.code == StatusCode::kInvalidArgument);
  CHECK(std::string(refused.message).find("race") != std::string::npos);
  std::size_t capacity = 0;
  REQUIRE(checkpoint_capacity(nas, &capacity).ok());
  CHECK(capacity >= before.size());
}
