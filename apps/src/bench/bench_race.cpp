#include "bench/bench_race.h"

#include <algorithm>

#include "host/host.h"
#include "nasdqn/dqn.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/search_space.h"

namespace nasdqn_app {
namespace {

// The workspace of one update, sized for the largest of `space`, on the
// host heap (the app may allocate; the library never does).
struct Workspace {
  std::vector<std::vector<float>> floats;
  std::vector<std::uint8_t> actions, dones;
  nasdqn::DqnWorkspace ws;

  float* take(std::size_t n) {
    floats.emplace_back(n == 0 ? 1 : n);
    return floats.back().data();
  }

  Workspace(const nasdqn::SearchSpace& space, std::uint32_t batch) {
    const std::size_t width = nasdqn::max_units(space);
    ws.states = take(batch * 3u);
    ws.next_states = take(batch * 3u);
    ws.rewards = take(batch);
    actions.resize(batch);
    dones.resize(batch);
    ws.actions = actions.data();
    ws.dones = dones.data();
    for (std::size_t l = 0; l < nasdqn::max_layers(space); ++l) ws.hidden[l] = take(batch * width);
    ws.scratch_a = take(batch * width);
    ws.scratch_b = take(batch * width);
    ws.q = take(batch * 3u);
    ws.q_next_online = take(batch * 3u);
    ws.q_next_target = take(batch * 3u);
    ws.dq = take(batch * 3u);
    ws.grads = take(nasdqn::max_param_count(space));
    ws.transpose = take(nasdqn::max_layer_weights(space));
  }
};

// A full ring of transitions from random actions on the pendulum: the
// values do not change the cost, only the shapes and the batch do.
void fill_replay(nasdqn::ReplayBuffer& replay, nasdqn::Rng& rng) {
  const nasdqn::PendulumConfig env;
  nasdqn::PendulumState s = nasdqn::pendulum_reset(env, rng);
  for (std::uint32_t k = 0; k < replay.capacity; ++k) {
    nasdqn::Transition tr;
    nasdqn::pendulum_observe(s, tr.state);
    const std::uint32_t action = nasdqn::rng_below(rng, nasdqn::kActionCount);
    const nasdqn::PendulumStep out = nasdqn::pendulum_step_unchecked(env, &s, action);
    for (int d = 0; d < nasdqn::kObservationSize; ++d) tr.next_state[d] = out.observation[d];
    tr.reward = out.reward;
    tr.action = static_cast<std::uint8_t>(action);
    tr.end = out.done ? nasdqn::TransitionEnd::kTruncated : nasdqn::TransitionEnd::kContinues;
    nasdqn::replay_push(replay, tr);
    if (out.done) s = nasdqn::pendulum_reset(env, rng);
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace

RaceBenchRow bench_race(nasdqn::Activation act, double seconds) {
  RaceBenchRow row;
  row.shapes = {{2, 32, act}, {3, 64, act}, {4, 128, act}, {2, 128, act}};
  nasdqn::DqnConfig dqn;
  row.batch = dqn.batch_size;
  nasdqn::SearchSpace space{};
  for (const nasdqn::ArchConfig& a : row.shapes) space.configs[space.size++] = a;

  nasdqn::Rng rng = nasdqn::rng_from_seed(1);
  // Each candidate's online network and its target (a copy of it).
  std::vector<std::vector<float>> params(2 * row.shapes.size());
  std::vector<nasdqn::MlpView> online, target;
  for (std::size_t k = 0; k < row.shapes.size(); ++k) {
    const nasdqn::ArchConfig& a = row.shapes[k];
    params[2 * k].resize(nasdqn::param_count(a));
    online.push_back(nasdqn::MlpView{a, params[2 * k].data()});
    nasdqn::mlp_init(online.back(), rng);
    params[2 * k + 1] = params[2 * k];
    target.push_back(nasdqn::MlpView{a, params[2 * k + 1].data()});
  }
  std::vector<float> slots(dqn.replay_capacity * nasdqn::replay_slot_words(nasdqn::kObservationSize));
  nasdqn::ReplayBuffer replay;
  if (!nasdqn::replay_init(&replay, slots.data(), dqn.replay_capacity, nasdqn::kObservationSize).ok()) return row;
  fill_replay(replay, rng);
  Workspace work(space, dqn.batch_size);

  auto shared = [&] {
    nasdqn::dqn_gather(dqn, replay, rng, work.ws);
    for (std::size_t k = 0; k < online.size(); ++k) nasdqn::dqn_learn(dqn, online[k], target[k], work.ws);
  };
  auto separate = [&] {
    for (std::size_t k = 0; k < online.size(); ++k) nasdqn::dqn_update(dqn, online[k], target[k], replay, rng, work.ws);
  };
  for (int k = 0; k < 20; ++k) {
    shared();
    separate();
  }
  // Alternating steps of the two ways, each pair compared on its own and
  // every other pair in the other order: the median of the pairs' ratios
  // holds up when other processes share the core.
  std::vector<double> shared_us, separate_us, ratios;
  const double start = nasdqn_host::monotonic_seconds();
  for (std::size_t pair = 0; pair == 0 || nasdqn_host::monotonic_seconds() - start < seconds; ++pair) {
    const bool shared_first = pair % 2 == 0;
    const double t0 = nasdqn_host::monotonic_seconds();
    shared_first ? shared() : separate();
    const double t1 = nasdqn_host::monotonic_seconds();
    shared_first ? separate() : shared();
    const double t2 = nasdqn_host::monotonic_seconds();
    const double s = shared_first ? t1 - t0 : t2 - t1;
    const double d = shared_first ? t2 - t1 : t1 - t0;
    shared_us.push_back(s * 1e6);
    separate_us.push_back(d * 1e6);
    ratios.push_back(s / d);
  }
  row.shared_us = median(shared_us);
  row.separate_us = median(separate_us);
  row.ratio = median(ratios);
  row.pairs = ratios.size();
  return row;
}

}  // namespace nasdqn_app
