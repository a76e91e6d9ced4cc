// What the agent table answers for each kind of agent, through the public
// calls that replace reading an agent's state: the kept networks
// (trainer_candidate), the random-policy return and the network deployed.
#include <doctest/doctest.h>

#include <initializer_list>

#include "nasdqn/agents.h"
#include "nasdqn/golden.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

TEST_CASE("agent table: the agents of one pooled network keep none") {
  for (const char* name : {"nas", "random", "medium"}) {
    CAPTURE(name);
    TrainerBox box(golden_config(static_cast<std::uint32_t>(agent_preset_index(name))));
    trainer_run(*box, nullptr);
    CHECK(trainer_candidate_count(*box) == 0u);
    CHECK(trainer_candidate(*box, 0).network.params == nullptr);
    CHECK(trainer_random_return(*box) == 0.0f);
  }
}

TEST_CASE("agent table: grow's kept networks are its evaluated rungs, in order") {
  TrainerBox box(golden_config(static_cast<std::uint32_t>(agent_preset_index("grow"))));
  Trainer& t = *box;
  CHECK(trainer_candidate_count(t) == 0u);  // nothing evaluated yet
  trainer_run(t, nullptr);
  std::uint32_t kept = 0;
  for (std::uint16_t r = 0; r < t.space.size; ++r) kept += t.grow.snapshot_kept[r] ? 1u : 0u;
  REQUIRE(kept >= 2u);  // the scenario grows once
  REQUIRE(trainer_candidate_count(t) == kept);
  std::uint32_t k = 0;
  for (std::uint16_t r = 0; r < t.space.size; ++r) {
    if (!t.grow.snapshot_kept[r]) continue;
    const TrainerCandidate c = trainer_candidate(t, k++);
    CHECK(c.network.arch == t.space.configs[r]);
    CHECK(c.network.params == t.grow.snapshots[r]);
    CHECK(c.evaluated);
    CHECK_FALSE(c.acting);
    CHECK(c.evaluation == t.grow.snapshot_eval[r]);
  }
  CHECK(trainer_candidate(t, kept).network.params == nullptr);
  CHECK(trainer_random_return(t) == t.grow.random_return);
}

TEST_CASE("agent table: a race's candidates are its slots, the incumbent acting") {
  TrainerBox box(golden_config(static_cast<std::uint32_t>(agent_preset_index("race"))));
  Trainer& t = *box;
  trainer_run(t, nullptr);
  REQUIRE(trainer_candidate_count(t) == t.config.race.challengers + 1u);
  std::uint32_t acting = 0;
  for (std::uint32_t k = 0; k < trainer_candidate_count(t); ++k) {
    const TrainerCandidate c = trainer_candidate(t, k);
    CHECK(c.network.arch == t.space.configs[t.race.config[k]]);
    CHECK(c.evaluation == t.race.eval_mean[k]);
    CHECK(c.evaluated == t.race.evaluated[k]);
    if (c.acting) {
      acting += 1u;
      CHECK(c.network.params == t.online.params);
    }
  }
  CHECK(acting == 1u);
  CHECK(trainer_candidate(t, trainer_candidate_count(t)).network.params == nullptr);
  CHECK(trainer_random_return(t) == t.race.random_return);
  // The default deployment is the incumbent.
  CHECK(trainer_trained_network(t).params == t.online.params);
}

TEST_CASE("agent table: an uninitialised trainer has no candidates") {
  Trainer t;
  CHECK(trainer_candidate_count(t) == 0u);
  CHECK(trainer_candidate(t, 0).network.params == nullptr);
  CHECK(trainer_random_return(t) == 0.0f);
}
