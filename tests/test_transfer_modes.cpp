// The transfer modes of nasdqn/transfer.h: preserve is exact where it says
// it is, the trainer records what each switch did, the guard refuses what
// it must, and a finished run deploys the network it trained.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/search_space.h"
#include "nasdqn/trainer.h"
#include "support/trained_nets.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {

constexpr std::uint32_t kProbes = 64;

// Observations over the trainer's default probe box.
std::vector<float> probe_observations() {
  Rng rng = rng_from_seed(77);
  std::vector<float> x(kProbes * kObservationSize);
  for (std::uint32_t p = 0; p < kProbes; ++p) {
    PendulumState s;
    s.theta = rng_uniform(rng, -0.5f, 0.5f);
    s.omega = rng_uniform(rng, -1.0f, 1.0f);
    pendulum_observe(s, &x[p * kObservationSize]);
  }
  return x;
}

std::vector<float> q_of(const MlpView& net, const std::vector<float>& x) {
  std::vector<float> a(kProbes * kMaxUnits), b(kProbes * kMaxUnits), q(kProbes * kActionCount);
  mlp_forward(net, x.data(), kProbes, a.data(), b.data(), q.data());
  return q;
}

std::uint32_t bits(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

std::vector<float> params_of(const MlpView& net) {
  return std::vector<float>(net.params, net.params + param_count(net.arch));
}

}  // namespace

TEST_CASE("preserve: every widening and ReLU-deepening pair computes the trained network's Q exactly") {
  const SearchSpace space = paper_search_space();
  const std::vector<std::vector<float>> trained = nasdqn_test::trained_networks(space);
  const std::vector<float> x = probe_observations();
  std::size_t exact_pairs = 0;
  for (std::uint16_t s = 0; s < space.size; ++s) {
    const ArchConfig from = space.configs[s];
    std::vector<float> src = trained[s];
    const MlpView old_net{from, src.data()};
    const std::vector<float> q_old = q_of(old_net, x);
    for (std::uint16_t d = 0; d < space.size; ++d) {
      const ArchConfig to = space.configs[d];
      if (d == s || !transfer_is_exact(from, to)) continue;
      CAPTURE(s);
      CAPTURE(d);
      exact_pairs += 1;
      std::vector<float> dst(param_count(to));
      Rng init = rng_from_seed(900u + d);
      const MlpView new_net{to, dst.data()};
      mlp_init(new_net, init);
      REQUIRE(transfer_weights_preserve(old_net, new_net));
      const std::vector<float> q_new = q_of(new_net, x);
      float max_q = 0.0f, max_dq = 0.0f;
      std::size_t differing_bits = 0;
      for (std::size_t k = 0; k < q_old.size(); ++k) {
        max_q = std::fmax(max_q, std::fabs(q_old[k]));
        max_dq = std::fmax(max_dq, std::fabs(q_new[k] - q_old[k]));
        differing_bits += bits(q_new[k]) != bits(q_old[k]) ? 1u : 0u;
      }
      CHECK(max_q > 0.0f);
      CHECK(max_dq <= 1e-5f * max_q);  // the required bound
      CHECK(differing_bits == 0u);     // and what the construction promises: the same bits
      for (std::uint32_t p = 0; p < kProbes; ++p) {
        CHECK(argmax_action(&q_new[p * kActionCount], kActionCount) == argmax_action(&q_old[p * kActionCount], kActionCount));
      }
    }
  }
  // Same activation, U' >= U, and L' == L (any activation) or L' > L (ReLU):
  // ReLU 6 x 6 - 9 same-shape pairs, tanh and LeakyReLU 3 x 3 widening each.
  CHECK(exact_pairs == 27u + 9u + 9u);
}

TEST_CASE("preserve falls back to the overlap copy where no exact transform exists") {
  const SearchSpace space = paper_search_space();
  std::size_t inexact = 0;
  for (std::uint16_t s = 0; s < space.size; ++s) {
    const ArchConfig from = space.configs[s];
    std::vector<float> src(param_count(from));
    Rng r = rng_from_seed(5u + s);
    mlp_init(MlpView{from, src.data()}, r);
    for (float& v : src) v = v + 0.25f;
    for (std::uint16_t d = 0; d < space.size; ++d) {
      const ArchConfig to = space.configs[d];
      if (transfer_is_exact(from, to)) continue;
      inexact += 1;
      std::vector<float> a(param_count(to)), b(param_count(to));
      Rng ia = rng_from_seed(40u + d), ib = ia;
      mlp_init(MlpView{to, a.data()}, ia);
      mlp_init(MlpView{to, b.data()}, ib);
      CHECK_FALSE(transfer_weights_preserve(MlpView{from, src.data()}, MlpView{to, a.data()}));
      transfer_weights(MlpView{from, src.data()}, MlpView{to, b.data()});
      CHECK(a == b);
    }
  }
  CHECK(inexact == 729u - 27u - 45u);  // 27 identical pairs are exact too
}

TEST_CASE("transfer configuration: every bad value is refused with its name") {
  TrainerConfig good;
  CHECK(trainer_config_validate(good).ok());
  auto refused = [&](void (*edit)(TransferConfig&), const char* name) {
    TrainerConfig c = good;
    edit(c.transfer);
    const Status s = trainer_config_validate(c);
    CHECK_FALSE(s.ok());
    CHECK(std::strstr(s.message, name) != nullptr);
  };
  refused([](TransferConfig& t) { t.mode = static_cast<TransferMode>(4); }, "transfer.mode");
  refused([](TransferConfig& t) { t.distill_tolerance = 0.0f; }, "distill_tolerance");
  refused([](TransferConfig& t) { t.distill_tolerance = NAN; }, "distill_tolerance");
  refused([](TransferConfig& t) { t.distill_agreement = 1.5f; }, "distill_agreement");
  refused([](TransferConfig& t) { t.distill_max_steps = 0; }, "distill_max_steps");
  refused([](TransferConfig& t) { t.distill_check_every = 0; }, "distill_check_every");
  refused([](TransferConfig& t) { t.distill_learning_rate = -1.0f; }, "distill_learning_rate");
  refused([](TransferConfig& t) { t.distill_grad_clip = INFINITY; }, "distill_grad_clip");
  refused([](TransferConfig& t) { t.distill_box_fraction = 2.0f; }, "distill_box_fraction");
  refused([](TransferConfig& t) { t.distill_advantage_weight = -1.0f; }, "distill_advantage_weight");
  refused([](TransferConfig& t) { t.guard_max_relative_drift = -0.1f; }, "guard_max_relative_drift");
}

TEST_CASE("preserve+distill: each switch's record says what the transfer and the distillation did") {
  const TrainerConfig c = golden_config(5);  // nas-fp
  REQUIRE(c.transfer.mode == TransferMode::kPreserveDistill);
  TrainerBox box(c);
  std::vector<DecisionRecord> records;
  TrainerSink sink;
  sink.context = &records;
  sink.on_decision = [](void* ctx, const DecisionRecord& r) {
    static_cast<std::vector<DecisionRecord>*>(ctx)->push_back(r);
  };
  trainer_run(*box, &sink);
  std::size_t switched = 0;
  for (const DecisionRecord& r : records) {
    CAPTURE(r.update);
    CHECK(r.transfer_mode == TransferMode::kPreserveDistill);
    if (!r.switched) {
      CHECK(r.distill_steps == 0u);
      continue;
    }
    switched += 1;
    const ArchConfig from = box->space.configs[r.previous_index];
    const ArchConfig to = box->space.configs[r.sample.chosen];
    CHECK(r.transfer_exact == transfer_is_exact(from, to));
    if (r.transfer_exact) {
      CHECK(r.q_drift_max == 0.0f);
      CHECK(r.greedy_agreement == 1.0f);
      CHECK(r.distill_steps == 0u);  // nothing to repair
    } else {
      CHECK(r.distill_steps >= 1u);
      CHECK(r.q_drift_rel_rmse_after < r.q_drift_rel_rmse);
    }
    // The stopping rule: both targets met, or the cap reached.
    const bool met = r.q_drift_rel_rmse_after <= c.transfer.distill_tolerance &&
                     r.greedy_agreement_after >= c.transfer.distill_agreement;
    CHECK((met || r.distill_steps == c.transfer.distill_max_steps));
    CHECK(r.q_drift_max_after >= r.q_drift_mean_after);
    CHECK_FALSE(r.refused);
  }
  CHECK(switched == box->switches);
  CHECK(switched >= 1u);
}

TEST_CASE("the guard refuses a switch that stays above its bound: old network, whole replay") {
  TrainerConfig c = golden_config(0);  // nas, overlap: three switches without the guard
  c.transfer.guard = true;
  c.transfer.guard_max_relative_drift = 0.0f;  // an overlap copy never meets 0
  TrainerBox box(c);
  struct Seen {
    std::vector<DecisionRecord> records;
    std::vector<std::uint16_t> current_after;
    const Trainer* t;
  } seen{{}, {}, box.trainer.get()};
  TrainerSink sink;
  sink.context = &seen;
  sink.on_decision = [](void* ctx, const DecisionRecord& r) {
    Seen& s = *static_cast<Seen*>(ctx);
    s.records.push_back(r);
    s.current_after.push_back(s.t->current);
  };
  trainer_run(*box, &sink);
  CHECK(box->switches == 0u);
  std::size_t refused = 0;
  for (std::size_t k = 0; k < seen.records.size(); ++k) {
    const DecisionRecord& r = seen.records[k];
    CAPTURE(r.update);
    CHECK_FALSE(r.switched);
    CHECK(seen.current_after[k] == r.previous_index);
    CHECK(r.replay_after == r.replay_before);
    if (r.sample.chosen != r.previous_index) {
      CHECK(r.refused);
      CHECK(r.q_drift_rel_rmse_after > 0.0f);
      refused += 1;
    }
  }
  // Refusals keep c_current, so later updates may not try a switch at all.
  CHECK(refused >= 1u);
}

TEST_CASE("a run whose final update switched deploys the network it trained, also after a checkpoint") {
  const TrainerConfig c = golden_config(0);  // nas: its update after episode 9 switches
  // The same run without Algorithm 1's final update ends holding exactly the
  // network trained in the last interval (every step before is the same).
  TrainerConfig keep = c;
  keep.final_architecture_update = false;
  TrainerBox kept(keep);
  trainer_run(*kept, nullptr);
  CHECK_FALSE(kept->deploy_previous);
  CHECK(trainer_trained_network(*kept).params == kept->online.params);
  const ArchConfig trained_arch = kept->online.arch;
  const std::vector<float> trained = params_of(kept->online);

  TrainerBox box(c);
  trainer_run(*box, nullptr);
  REQUIRE(box->deploy_previous);
  CHECK(box->online.arch != trained_arch);
  const MlpView deployed = trainer_trained_network(*box);
  CHECK(deployed.arch == trained_arch);
  CHECK(params_of(deployed) == trained);

  std::size_t capacity = 0;
  REQUIRE(checkpoint_capacity(c, &capacity).ok());
  std::vector<std::uint8_t> bytes(capacity);
  std::size_t written = 0;
  REQUIRE(checkpoint_save(*box, bytes.data(), bytes.size(), &written).ok());
  TrainerBox loaded(c);
  REQUIRE(checkpoint_load(*loaded, bytes.data(), written).ok());
  CHECK(loaded->deploy_previous);
  CHECK(trainer_trained_network(*loaded).arch == trained_arch);
  CHECK(params_of(trainer_trained_network(*loaded)) == trained);
  CHECK(params_of(loaded->online) == params_of(box->online));
  // A corrupted flag is refused: a deployed network needs a finished run.
  TrainerBox fresh(c);
  trainer_run_episode(*fresh, nullptr);
  fresh->deploy_previous = true;
  fresh->previous_index = static_cast<std::uint16_t>((fresh->current + 1u) % fresh->space.size);
  std::vector<std::uint8_t> odd(capacity);
  REQUIRE(checkpoint_save(*fresh, odd.data(), odd.size(), &written).ok());
  TrainerBox target(c);
  CHECK(checkpoint_load(*target, odd.data(), written).code == StatusCode::kCorruptData);
}
