// The threshold rule of yardstick.h: the paper's 150 on the paper's
// pendulum, 75% of the optimal mean return on any other. The yardsticks
// here are given, not solved (test_optimal covers the DP itself).
#include <doctest/doctest.h>

#include <cmath>

#include "report/published_results.h"
#include "report/yardstick.h"

using namespace nasdqn_app;

namespace {

Yardstick given(double optimal) {
  Yardstick y;
  y.optimal = optimal;
  y.zero_torque = -75.0;
  y.random_action = -77.0;
  y.known = true;
  return y;
}

}  // namespace

TEST_CASE("yardstick: the paper's pendulum is recognised however config.json spells it") {
  CHECK(is_paper_pendulum({}));
  CHECK(is_paper_pendulum({{"env.gravity", "9.80000019"}, {"env.init_theta", "0.100000001"}, {"dqn.gamma", "0.9"}}));
  CHECK(is_paper_pendulum({{"env.horizon", "200"}, {"env.torque_cost", "0.001"}}));
  CHECK_FALSE(is_paper_pendulum({{"env.init_theta", "0.5"}}));
  CHECK_FALSE(is_paper_pendulum({{"env.init_omega", "0.5"}}));
  CHECK_FALSE(is_paper_pendulum({{"env.horizon", "30"}}));
  CHECK_FALSE(is_paper_pendulum({{"env.max_torque", "1"}}));
}

TEST_CASE("yardstick: the threshold stays 150 on the paper's pendulum, is 75% of the optimum elsewhere") {
  const ReportOptions paper;
  REQUIRE(paper.metrics.threshold == 150.0);
  REQUIRE(paper.threshold_note.empty());

  ReportOptions balance;
  adapt_threshold({{"env.init_theta", "0.100000001"}}, given(199.93), &balance);
  CHECK(balance.metrics.threshold == 150.0);
  CHECK(balance.threshold_note.empty());

  ReportOptions swingup;
  adapt_threshold({{"env.init_theta", "3.14159274"}}, given(51.51), &swingup);
  CHECK(swingup.metrics.threshold == doctest::Approx(0.75 * 51.51).epsilon(1e-12));
  CHECK(swingup.threshold_note.find("75% of this pendulum's optimal mean return 51.51") != std::string::npos);

  // No yardstick, or an optimum a fraction of which would lie above it:
  // the threshold is left alone.
  for (const Yardstick& y : {Yardstick{}, given(-3.0), given(0.0)}) {
    ReportOptions o;
    adapt_threshold({{"env.init_theta", "3.14159274"}}, y, &o);
    CHECK(o.metrics.threshold == 150.0);
    CHECK(o.threshold_note.empty());
  }
}

TEST_CASE("yardstick_of: solved once per pendulum, remembered, and right after eviction") {
  // Horizon 1 needs no grid: the optimum is the mean of cos(theta0) over
  // the box (zero torque costs nothing), sin(b)/b for a box [-b, b].
  const auto pendulum = [](double b) {
    return ConfigParams{{"env.horizon", "1"}, {"env.init_omega", "0"}, {"env.init_theta", std::to_string(b)}};
  };
  const unsigned long before = yardstick_solves();
  const Yardstick a = yardstick_of(pendulum(0.5));
  const Yardstick b = yardstick_of(pendulum(1.0));
  REQUIRE((a.known && b.known));
  CHECK(a.optimal == doctest::Approx(std::sin(0.5) / 0.5).epsilon(1e-6));
  CHECK(b.optimal == doctest::Approx(std::sin(1.0) / 1.0).epsilon(1e-6));
  CHECK(yardstick_solves() == before + 2);
  CHECK(yardstick_of(pendulum(0.5)).optimal == a.optimal);  // from the memo
  CHECK(yardstick_of(pendulum(1.0)).optimal == b.optimal);
  CHECK(yardstick_solves() == before + 2);
  // Eight other pendulums push both out; asked again, they are solved again.
  for (int k = 0; k < 8; ++k) yardstick_of(pendulum(0.1 + 0.05 * k));
  CHECK(yardstick_solves() == before + 10);
  CHECK(yardstick_of(pendulum(0.5)).optimal == a.optimal);
  CHECK(yardstick_solves() == before + 11);
}

TEST_CASE("yardstick: percent of optimal") {
  CHECK(percent_of_optimal(given(200.0), 150.0) == doctest::Approx(75.0));
  CHECK(std::isnan(percent_of_optimal(Yardstick{}, 150.0)));
  CHECK(std::isnan(percent_of_optimal(given(200.0), std::nan(""))));
  CHECK(std::isnan(percent_of_optimal(given(-5.0), 1.0)));
}

TEST_CASE("yardstick: a Gymnasium plant's threshold and published results; an external plant's threshold") {
  ReportOptions cartpole;
  adapt_threshold({{"plant", "cartpole"}}, Yardstick{}, &cartpole);
  CHECK(cartpole.metrics.threshold == 475.0);
  CHECK(cartpole.gymnasium_id == "CartPole-v1");
  for (const char* id : {"CartPole-v1", "Acrobot-v1", "MountainCar-v0"}) {
    CAPTURE(id);
    const std::vector<PublishedResult> published = published_dqn_results(id);
    REQUIRE(published.size() == 2u);
    const std::vector<std::vector<std::string>> rows = published_table_rows(published);
    CHECK(rows.front().front().find("rl-baselines3-zoo") != std::string::npos);
    CHECK(rows.back().front().find("CleanRL") != std::string::npos);
    CHECK(rows.front().size() == published_table_header().size());
  }
  CHECK(published_dqn_results("").empty());
  CHECK(published_dqn_results("Pendulum-v1").empty());
  ReportOptions pendulum;
  adapt_threshold({{"env.init_theta", "0.100000001"}}, given(199.93), &pendulum);
  CHECK(pendulum.gymnasium_id.empty());

  // A plant outside the library: its declared threshold, or else the best
  // return an episode can earn.
  ReportOptions declared;
  adapt_threshold({{"plant", "external"}, {"external.horizon", "200"}, {"external.reward_max", "0"},
                   {"external.solved_return", "-110"}},
                  Yardstick{}, &declared);
  CHECK(declared.metrics.threshold == -110.0);
  CHECK(declared.threshold_note.find("the plant's declared reward threshold") != std::string::npos);
  CHECK(declared.gymnasium_id.empty());
  ReportOptions undeclared;
  adapt_threshold({{"plant", "external"}, {"external.horizon", "100"}, {"external.reward_max", "1"}}, Yardstick{},
                  &undeclared);
  CHECK(undeclared.metrics.threshold == 100.0);
  CHECK(undeclared.threshold_note.find("declares no reward threshold") != std::string::npos);
}
