// Distillation on all 729 ordered pairs of the paper's space (slow: minutes
// of CPU at -O3, so it runs in the gcc -O3 build only, like the learning
// test). Each pair starts from the preserve transfer (exact pairs need no
// step) and distils a briefly trained teacher with the default settings.
// The distillation targets (relative RMSE <= 1% and greedy agreement >= 99% on
// the probes within the step cap) are reported pair by pair; lib/README.md
// says which pairs miss them and why. NASDQN_DISTILL_SHARD=k/n keeps the
// teachers s with s % n == k (ctest runs quarter 0 by default and all four
// quarters with tools/test --full; tests/CMakeLists.txt says why); unset,
// every pair.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "architecture_update.h"
#include "distill.h"
#include "nasdqn/search_space.h"
#include "nasdqn/trainer.h"
#include "support/trained_nets.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {

// A trainer whose carved buffers (workspace at the space's largest network,
// Adam moments, probes) and replay memory host the distillations.
TrainerConfig host_config() {
  TrainerConfig c = nasdqn_test::short_training(fixed_medium(), 7);
  c.agent = AgentKind::kNasDqn;
  c.space = paper_search_space();
  c.transfer.mode = TransferMode::kPreserveDistill;
  c.probe_states = 64;
  c.dqn.batch_size = 16;  // distillation batches too: 729 pairs in about a minute
  c.total_episodes = 100;
  return c;
}

struct Shard {
  unsigned index = 0, count = 1;
};

Shard shard_from_env() {
  Shard sh;
  const char* v = std::getenv("NASDQN_DISTILL_SHARD");
  if (v == nullptr) return sh;
  unsigned k = 0, n = 0;
  REQUIRE_MESSAGE(std::sscanf(v, "%u/%u", &k, &n) == 2, "NASDQN_DISTILL_SHARD must be k/n");
  REQUIRE((n >= 1 && k < n));
  sh.index = k;
  sh.count = n;
  return sh;
}

struct PairResult {
  DistillResult distilled;
  ProbeFit before;
  std::vector<float> params;
};

PairResult distil_pair(Trainer& host, const MlpView& teacher, const ArchConfig& to, std::uint32_t pair) {
  PairResult out;
  out.params.assign(param_count(to), 0.0f);
  const MlpView student{to, out.params.data()};
  Rng init = rng_from_seed(3000u + pair);
  mlp_init(student, init);
  transfer_weights_preserve(teacher, student);
  const ProbeSet probes = trainer_probes(host);
  mlp_forward(teacher, probes.x, probes.count, probes.scratch_a, probes.scratch_b, host.probe_q_old);
  out.before = measure_probe_fit(student, probes);
  const DistillMemory mem = trainer_distill_memory(host);
  Rng rng = rng_from_seed(7000u + pair);
  out.distilled = distill(host.config.transfer, teacher, student, host.replay, host.config.dqn.batch_size, rng,
                          host.work, mem, probes, out.before);
  return out;
}

}  // namespace

TEST_CASE("distillation on all 729 ordered pairs: the stopping rule, the improvement, and who misses the targets") {
  const SearchSpace space = paper_search_space();
  std::vector<std::vector<float>> trained = nasdqn_test::trained_networks(space);
  TrainerBox host(host_config());
  for (int e = 0; e < 2; ++e) trainer_run_episode(*host, nullptr);  // 80 replay states
  const TransferConfig& tc = host->config.transfer;

  const Shard shard = shard_from_env();
  std::size_t met = 0, rmse_met = 0, at_cap = 0, pairs = 0;
  std::uint64_t steps = 0;
  std::string misses;
  for (std::uint16_t s = 0; s < space.size; ++s) {
    if (s % shard.count != shard.index) continue;
    const MlpView teacher{space.configs[s], trained[s].data()};
    for (std::uint16_t d = 0; d < space.size; ++d) {
      const ArchConfig to = space.configs[d];
      const std::uint32_t pair = static_cast<std::uint32_t>(s) * space.size + d;
      CAPTURE(s);
      CAPTURE(d);
      const PairResult r = distil_pair(*host, teacher, to, pair);
      const ProbeFit& f = r.distilled.fit;
      const bool ok = f.rel_rmse <= tc.distill_tolerance && f.agreement >= tc.distill_agreement;
      // The stopping rule: it stops exactly when both targets hold, or at the cap.
      CHECK((ok || r.distilled.steps == tc.distill_max_steps));
      const bool met_before =
          r.before.rel_rmse <= tc.distill_tolerance && r.before.agreement >= tc.distill_agreement;
      if (transfer_is_exact(space.configs[s], to)) {
        CHECK(r.distilled.steps == 0u);
        CHECK(f.rel_rmse == 0.0f);
      } else if (met_before) {
        CHECK(r.distilled.steps == 0u);  // an overlap copy that already fits needs no step
      } else {
        CHECK(r.distilled.steps >= 1u);
        // It may trade a little RMSE for agreement, never beyond the tolerance.
        CHECK(f.rel_rmse <= std::max(r.before.rel_rmse, tc.distill_tolerance));
      }
      ++pairs;
      met += ok ? 1u : 0u;
      rmse_met += f.rel_rmse <= tc.distill_tolerance ? 1u : 0u;
      at_cap += r.distilled.steps == tc.distill_max_steps ? 1u : 0u;
      steps += r.distilled.steps;
      if (!ok) {
        char arch_from[24], arch_to[24], line[160];
        arch_name(space.configs[s], arch_from, sizeof arch_from);
        arch_name(to, arch_to, sizeof arch_to);
        std::snprintf(line, sizeof line, "  %s -> %s: rel RMSE %.4f, agreement %.3f after %u steps\n", arch_from,
                      arch_to, static_cast<double>(f.rel_rmse), static_cast<double>(f.agreement),
                      r.distilled.steps);
        misses += line;
      }
    }
  }
  // Deterministic: one inexact pair again, bit for bit.
  const MlpView teacher{space.configs[26], trained[26].data()};
  const PairResult a = distil_pair(*host, teacher, space.configs[0], 26u * 27u);
  const PairResult b = distil_pair(*host, teacher, space.configs[0], 26u * 27u);
  CHECK(a.params == b.params);
  CHECK(a.distilled.steps == b.distilled.steps);

  CHECK(pairs > 0);
  MESSAGE("distillation (teachers " << shard.index << " mod " << shard.count << "): " << met << " of " << pairs
                                    << " pairs met both targets, " << rmse_met
                           << " the RMSE tolerance; " << at_cap << " stopped at the cap of " << tc.distill_max_steps
                           << " steps; " << steps << " steps in all");
  if (!misses.empty()) MESSAGE("pairs that miss a target within the cap:\n" << misses);
}
