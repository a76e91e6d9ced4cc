// A controller running an exported policy: the loop a firmware would run,
// on the host. Reads a policy blob (nasdqn export --format blob), then for
// 10 episodes: reset the pendulum, and every control period read the
// sensors (the observation), ask the policy for an action, apply the
// torque. Prints each episode's return and their mean.
//
//   nasdqn_controller_example POLICY_FILE [SEED]
//
// Initial states are those of `nasdqn evaluate --episodes 10 --seed SEED`
// (default seed 1): pendulum_reset draws from rng_for_stream(SEED,
// RngStream::kEvaluation), and the statistics go through the same
// nasdqn::return_stats_add, so both print the same mean_return bit for bit.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "host/host.h"
#include "nasdqn/policy.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || std::string(argv[1]) == "--help") {
    std::fprintf(argc < 2 || argc > 3 ? stderr : stdout, "usage: %s POLICY_FILE [SEED]\n", argv[0]);
    return argc < 2 || argc > 3 ? 2 : 0;
  }
  char* end = nullptr;
  const unsigned long long seed = argc == 3 ? std::strtoull(argv[2], &end, 10) : 1ull;
  if (argc == 3 && (end == argv[2] || *end != '\0')) {
    std::fprintf(stderr, "%s: SEED must be a whole number, got '%s'\n", argv[0], argv[2]);
    return 2;
  }

  // Init phase: everything that can fail happens here, once.
  std::string blob;
  if (!nasdqn_host::read_file(argv[1], &blob)) {
    std::fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[1]);
    return 2;
  }
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(blob.data());
  nasdqn::ArchConfig arch;
  nasdqn::Status s = nasdqn::policy_blob_arch(bytes, blob.size(), &arch);
  std::vector<float> storage;  // on a microcontroller: a static array
  nasdqn::Policy policy;
  if (s.ok()) {
    storage.resize(nasdqn::policy_storage_bytes(arch) / sizeof(float));
    s = nasdqn::policy_init_from_blob(&policy, bytes, blob.size(), storage.data(), storage.size() * sizeof(float));
  }
  if (!s.ok()) {
    std::fprintf(stderr, "%s: %s: %s\n", argv[0], argv[1], s.message);
    return 2;
  }

  // Run phase: the control loop. Nothing below can fail or allocate.
  const nasdqn::PendulumConfig plant;  // the paper's pendulum, 200 steps of 20 ms
  nasdqn::Rng initial_states = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kEvaluation);
  nasdqn::ReturnStats stats;
  for (int episode = 1; episode <= 10; ++episode) {
    nasdqn::PendulumState state = nasdqn::pendulum_reset(plant, initial_states);
    float observation[nasdqn::kObservationSize];
    nasdqn::pendulum_observe(state, observation);           // read the sensors
    float episode_return = 0.0f;
    for (std::uint32_t t = 0; t < plant.horizon; ++t) {
      const std::uint32_t action = nasdqn::policy_act(policy, observation);  // torque (a - 1) * 2 N m
      const nasdqn::PendulumStep step = nasdqn::pendulum_step_unchecked(plant, &state, action);
      episode_return = episode_return + step.reward;
      for (int d = 0; d < nasdqn::kObservationSize; ++d) observation[d] = step.observation[d];
    }
    nasdqn::return_stats_add(stats, episode_return);
    std::printf("episode %d: return %.9g\n", episode, static_cast<double>(episode_return));
  }
  std::printf("mean_return: %.9g\n", static_cast<double>(stats.mean));
  return 0;
}
