// The Double-DQN update on hand-built networks whose Q-values are known:
// the target uses the online argmax and the target network's value, the
// Huber gradient is clipped, terminal transitions do not bootstrap.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "nasdqn/dqn.h"

using namespace nasdqn;

namespace {
// A 1x1 network with all weights zero: Q(s, .) = the output biases.
struct ConstNet {
  ArchConfig arch{1, 1, Activation::kRelu};
  std::vector<float> p;
  explicit ConstNet(float q0, float q1, float q2) : p(param_count(arch), 0.0f) {
    float* b = p.data() + layer_param_offset(arch, 1) + 1 * 3;
    b[0] = q0; b[1] = q1; b[2] = q2;
  }
  MlpView view() { return MlpView{arch, p.data()}; }
  float bias(int a) const { return p[layer_param_offset(arch, 1) + 3 + static_cast<std::size_t>(a)]; }
};

struct Work {
  std::vector<float> f;
  std::vector<std::uint8_t> u8;
  DqnWorkspace ws;
  explicit Work(std::uint32_t batch) : f(batch * 40 + 96), u8(batch * 2) {
    float* at = f.data();
    auto take = [&at](std::size_t n) { float* p = at; at += n; return p; };
    ws.states = take(batch * 3);
    ws.next_states = take(batch * 3);
    ws.rewards = take(batch);
    ws.actions = u8.data();
    ws.dones = u8.data() + batch;
    ws.hidden[0] = take(batch);
    ws.scratch_a = take(batch);
    ws.scratch_b = take(batch);
    ws.q = take(batch * 3);
    ws.q_next_online = take(batch * 3);
    ws.q_next_target = take(batch * 3);
    ws.dq = take(batch * 3);
    ws.grads = take(16);
    ws.transpose = take(16);
  }
};

float run_one(float reward, TransitionEnd end, std::uint8_t action, float q_online_s, bool bootstrap_on_time_limit = false,
              DqnOptimizer optimizer = DqnOptimizer::kSgd) {
  ConstNet online(q_online_s, 50.0f, 2.0f);  // argmax over s' is action 1
  ConstNet target(10.0f, 20.0f, 30.0f);     // target value of action 1 is 20
  std::vector<float> slots(replay_slot_words(3));
  ReplayBuffer replay;
  REQUIRE(replay_init(&replay, slots.data(), 1, 3).ok());
  Transition t{};
  t.reward = reward;
  t.action = action;
  t.end = end;
  replay_push(replay, t);
  DqnConfig c;
  c.bootstrap_on_time_limit = bootstrap_on_time_limit;
  c.optimizer = optimizer;
  c.batch_size = 2;  // the same transition twice (sampling with replacement)
  c.learning_rate = 0.5f;
  Work w(c.batch_size);
  Rng rng = rng_from_seed(1);
  std::vector<float> moments(2 * 16, 7.0f);
  AdamMoments adam{moments.data(), moments.data() + 16};
  adam_moments_reset(adam, 16);
  dqn_update(c, online.view(), target.view(), replay, rng, w.ws, &adam);
  // Only the chosen action's bias moves: b -= lr * clip(sum_n -clip(y-Q)/N).
  for (int a = 0; a < 3; ++a) {
    if (a != action) CHECK(online.bias(a) == ConstNet(q_online_s, 50.0f, 2.0f).bias(a));
  }
  return online.bias(action);
}
}  // namespace

TEST_CASE("Double DQN target: online picks a', target evaluates it; residual clipped to 1") {
  // y = 1 + 0.99 * 20 = 20.8 >> Q = 0: the residual clips to +1, the gradient
  // is -1 per sample, averaged: -1; the bias rises by lr * 1.
  CHECK(run_one(1.0f, TransitionEnd::kContinues, 0, 0.0f) == doctest::Approx(0.5f));
}

TEST_CASE("inside the Huber band the gradient is the residual itself") {
  // Q(s, a=0) = 20.5 and y = 20.8: residual 0.3, bias += 0.5 * 0.3.
  const float q = 20.5f;
  const float y = 1.0f + 0.99f * 20.0f;
  CHECK(run_one(1.0f, TransitionEnd::kContinues, 0, q) == doctest::Approx(q + 0.5f * (y - q)).epsilon(1e-6));
}

TEST_CASE("terminal transitions use y = r; truncated ones too unless time limits bootstrap") {
  // No bootstrap: y = r = 0.25, Q = 0.5 (action 0 bias), residual -0.25.
  const float no_bootstrap = 0.5f - 0.5f * 0.25f;
  CHECK(run_one(0.25f, TransitionEnd::kTerminated, 0, 0.5f) == doctest::Approx(no_bootstrap).epsilon(1e-6));
  CHECK(run_one(0.25f, TransitionEnd::kTerminated, 0, 0.5f, true) == doctest::Approx(no_bootstrap).epsilon(1e-6));
  CHECK(run_one(0.25f, TransitionEnd::kTruncated, 0, 0.5f) == doctest::Approx(no_bootstrap).epsilon(1e-6));
  // Bootstrapping through the time limit: y = 0.25 + 0.99 * 20, residual
  // clipped to +1, so the bias rises by lr.
  CHECK(run_one(0.25f, TransitionEnd::kTruncated, 0, 0.5f, true) == doctest::Approx(1.0f));
}

TEST_CASE("epsilon-greedy: epsilon 1 explores uniformly, epsilon 0 is greedy") {
  ConstNet net(0.0f, 3.0f, 1.0f);
  float sa[1], sb[1], q[3];
  const float obs[3] = {1.0f, 0.0f, 0.0f};
  Rng rng = rng_from_seed(2);
  int counts[3] = {};
  for (int k = 0; k < 30000; ++k) counts[dqn_select_action(net.view(), obs, 1.0f, rng, sa, sb, q)] += 1;
  for (int c : counts) CHECK(c == doctest::Approx(10000).epsilon(0.05));
  for (int k = 0; k < 100; ++k) CHECK(dqn_select_action(net.view(), obs, 0.0f, rng, sa, sb, q) == 1u);
}

TEST_CASE("learner config validation") {
  DqnConfig c;
  CHECK(dqn_validate(c).ok());
  c.gamma = 1.5f;
  CHECK(dqn_validate(c).code == StatusCode::kInvalidArgument);
  c = DqnConfig{};
  c.learning_rate = NAN;
  CHECK(dqn_validate(c).code == StatusCode::kNonFinite);
  c = DqnConfig{};
  c.replay_capacity = 0;
  CHECK(!dqn_validate(c).ok());
  c = DqnConfig{};
  c.learning_starts = c.replay_capacity + 1;
  CHECK(!dqn_validate(c).ok());
  c = DqnConfig{};
  c.batch_size = 0;
  CHECK(!dqn_validate(c).ok());
  c = DqnConfig{};
  c.epsilon_min = 0.5f;
  c.epsilon_start = 0.2f;
  CHECK(!dqn_validate(c).ok());
}

TEST_CASE("adam: the first step moves a parameter by lr times the sign of its clipped gradient") {
  // Inside the Huber band (residual 0.3): SGD moves the bias by lr * 0.3,
  // Adam's first step by lr * g / (|g| + 1e-8), lr in effect.
  const float q = 20.5f;
  const float y = 1.0f + 0.99f * 20.0f;
  CHECK(run_one(1.0f, TransitionEnd::kContinues, 0, q) == doctest::Approx(q + 0.5f * (y - q)).epsilon(1e-6));
  CHECK(run_one(1.0f, TransitionEnd::kContinues, 0, q, false, DqnOptimizer::kAdam) ==
        doctest::Approx(q + 0.5f).epsilon(1e-6));
  CHECK(std::string(dqn_optimizer_name(DqnOptimizer::kAdam)) == "adam");
  CHECK(std::string(dqn_optimizer_name(DqnOptimizer::kSgd)) == "sgd");
  CHECK(std::string(dqn_optimizer_name(static_cast<DqnOptimizer>(kDqnOptimizerCount))) == "unknown");
  DqnConfig c;
  c.optimizer = static_cast<DqnOptimizer>(kDqnOptimizerCount);
  CHECK(dqn_validate(c).code == StatusCode::kInvalidArgument);
}
