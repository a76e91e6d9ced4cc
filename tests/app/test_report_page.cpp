// The page a person reads: the result first, then the
// claims as a verdict table with the rules folded, the parameters last and
// folded, floats as a person writes them.
#include <doctest/doctest.h>

#include "cli_harness.h"
#include "report/report_format.h"

using namespace nasdqn_app_test;

TEST_CASE("shortest_float_text: the shortest form that reads back as the same float") {
  using nasdqn_app::shortest_float_text;
  CHECK(shortest_float_text("9.80000019") == "9.8");
  CHECK(shortest_float_text("0.00100000005") == "0.001");
  CHECK(shortest_float_text("0.99000001") == "0.99");
  CHECK(shortest_float_text("0.100000001") == "0.1");
  CHECK(shortest_float_text("3.14159274") == "3.1415927");
  CHECK(shortest_float_text("1e-05") == "1e-05");
  CHECK(shortest_float_text("2.5") == "2.5");
  // Not decimal fractions: unchanged.
  CHECK(shortest_float_text("200") == "200");
  CHECK(shortest_float_text("relu,tanh") == "relu,tanh");
  CHECK(shortest_float_text("1,2,3") == "1,2,3");
  CHECK(shortest_float_text("") == "");
  CHECK(shortest_float_text("0.5x") == "0.5x");
  CHECK(shortest_float_text("1e999") == "1e999");
}

TEST_CASE("report.html opens with the result; claims as a table; parameters last, folded, readable") {
  const std::string dir = scratch_dir("report_page");
  const Outcome o = run_cli(
      "run --agents nas,small --seeds 2 --episodes 6 --interval 2 --set env.horizon=30 --set dqn.learning_starts=40 "
      "--set dqn.batch_size=8 --set dqn.replay_capacity=200 --out r",
      dir);
  REQUIRE(o.exit_code == 0);
  const std::string html = slurp(dir + "/r/report.html");
  const std::size_t headline = html.find("<h2 id=\"headline\">");
  const std::size_t curves = html.find("<figure id=\"top-learning_curves.svg\">");
  const std::size_t claims = html.find("<h2 id=\"claims\">");
  const std::size_t summary = html.find("<h2 id=\"summary\">");
  const std::size_t params = html.find("<h2 id=\"parameters\">");
  REQUIRE(headline != std::string::npos);
  CHECK(headline < curves);
  CHECK(curves < claims);
  CHECK(claims < summary);
  CHECK(summary < params);
  CHECK(html.find("<th>final mean [95% CI]</th>") < claims);
  CHECK(html.find("<summary>How each verdict follows from the numbers</summary>") > claims);
  CHECK(html.find("parameters (config.json)</summary>") > params);
  CHECK(html.find("<td>env.gravity</td><td>9.8</td>") != std::string::npos);
  CHECK(html.find("9.80000019") == std::string::npos);
  // config.json itself keeps the exact round-trip text.
  CHECK(slurp(dir + "/r/config.json").find("\"env.gravity\": 9.80000019") != std::string::npos);
}
