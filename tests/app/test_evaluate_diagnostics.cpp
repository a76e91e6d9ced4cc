// The diagnosis options of `nasdqn evaluate` (--epsilon, --per-episode) and
// the optimum on the report's own evaluation states from `nasdqn optimal`:
// the measurements that tell a greedy-only failure, an unlucky snapshot and
// an evaluation sample unlike the training starts apart.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "cli_harness.h"

using namespace nasdqn_app_test;

namespace {

std::string value_of(const std::string& out, const std::string& key) {
  const std::size_t at = out.find(key + ": ");
  REQUIRE(at != std::string::npos);
  const std::size_t from = at + key.size() + 2;
  return out.substr(from, out.find('\n', from) - from);
}

}  // namespace

TEST_CASE("evaluate --per-episode at epsilon 0 is policy_evaluate episode for episode; --epsilon explores") {
  const std::string dir = scratch_dir("evaluate_diagnostics");
  REQUIRE(run_cli("train --agent small --seed 1 --episodes 3 --set env.horizon=30 --set dqn.learning_starts=40 "
                  "--set dqn.batch_size=8 --set dqn.replay_capacity=300 --out out",
                  dir)
              .exit_code == 0);
  const std::string policy = "--policy out/policies/small-seed1.policy --episodes 7 --set env.init_theta=3.14159274";
  const Outcome greedy = run_cli("evaluate " + policy, dir);
  const Outcome per = run_cli("evaluate " + policy + " --per-episode", dir);
  const Outcome eps = run_cli("evaluate " + policy + " --epsilon 0.5 --per-episode", dir);
  REQUIRE(greedy.exit_code == 0);
  REQUIRE(per.exit_code == 0);
  REQUIRE(eps.exit_code == 0);
  CHECK(value_of(per.out, "mean_return") == value_of(greedy.out, "mean_return"));
  CHECK(per.out.find("episode,theta0,omega0,return\n1,") != std::string::npos);
  CHECK(eps.out.find("epsilon-greedy (epsilon 0.5)") != std::string::npos);
  CHECK(value_of(eps.out, "mean_return") != value_of(greedy.out, "mean_return"));
  // Both modes face the same start states.
  std::istringstream a(per.out.substr(per.out.find("episode,theta0")));
  std::istringstream b(eps.out.substr(eps.out.find("episode,theta0")));
  std::string la, lb;
  int rows = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    CHECK(la.substr(0, la.rfind(',')) == lb.substr(0, lb.rfind(',')));
    rows += 1;
  }
  CHECK(rows == 8);  // header + 7 episodes
  for (const char* bad : {"--epsilon 1.5", "--epsilon -0.1", "--epsilon x"}) {
    CAPTURE(bad);
    const Outcome o = run_cli("evaluate " + policy + " " + bad, dir);
    CHECK(o.exit_code == 2);
  }
}

TEST_CASE("optimal also prints the optimum on the report's evaluation states") {
  const Outcome o = run_cli("optimal --grid 64 --set env.horizon=20");
  REQUIRE(o.exit_code == 0);
  CHECK(o.out.find("optimal mean return on the 100 evaluation states of greedy_mean: ") != std::string::npos);
}
