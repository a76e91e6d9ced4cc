// Per-run metrics against values computed by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "report/return_metrics.h"

using namespace nasdqn_app;

namespace {

std::vector<double> ramp(int first, int last) {
  std::vector<double> v;
  for (int i = first; i <= last; ++i) v.push_back(i);
  return v;
}

}  // namespace

TEST_CASE("final_return_stats uses the last 100 of 150 episodes") {
  // Returns 1..150: the window is 51..150, mean 100.5, population variance
  // of 100 consecutive integers (100^2 - 1) / 12.
  const FinalReturnStats f = final_return_stats(ramp(1, 150));
  CHECK(f.count == 100);
  CHECK(f.mean == doctest::Approx(100.5));
  CHECK(f.std == doctest::Approx(std::sqrt(9999.0 / 12.0)));
}

TEST_CASE("final_return_stats of a run shorter than the window uses every episode") {
  const FinalReturnStats f = final_return_stats(ramp(1, 10));
  CHECK(f.count == 10);
  CHECK(f.mean == doctest::Approx(5.5));
  CHECK(f.std == doctest::Approx(std::sqrt(99.0 / 12.0)));

  const FinalReturnStats one = final_return_stats({42.0});
  CHECK(one.count == 1);
  CHECK(one.mean == 42.0);
  CHECK(one.std == 0.0);
}

TEST_CASE("final_return_stats window is a parameter; std is the population std") {
  // Last 4 of 1..6: {3,4,5,6}, mean 4.5, deviations +-0.5, +-1.5 -> var 1.25.
  const FinalReturnStats f = final_return_stats(ramp(1, 6), 4);
  CHECK(f.count == 4);
  CHECK(f.mean == doctest::Approx(4.5));
  CHECK(f.std == doctest::Approx(std::sqrt(1.25)));
  // {90, 110} alternating: population std exactly 10 (sample std would not be).
  std::vector<double> alt;
  for (int i = 0; i < 100; ++i) alt.push_back(i % 2 == 0 ? 90.0 : 110.0);
  CHECK(final_return_stats(alt).std == doctest::Approx(10.0));
}

TEST_CASE("final_return_stats without episodes is NaN") {
  const FinalReturnStats f = final_return_stats({});
  CHECK(f.count == 0);
  CHECK(std::isnan(f.mean));
  CHECK(std::isnan(f.std));
}

TEST_CASE("peak_return is the largest single episode") {
  CHECK(peak_return({-3.0, 7.5, 2.0}) == 7.5);
  CHECK(peak_return({-3.0, -1.0}) == -1.0);
  CHECK(std::isnan(peak_return({})));
}

TEST_CASE("episodes_to_threshold: crossing computed by hand, exactly 150 does not count") {
  // 0 for episodes 1..60, then 300. The window e-49..e holds (e - 60) of the
  // 300s, so its mean is 6 (e - 60): exactly 150 at e = 85 (not above),
  // 156 at e = 86.
  std::vector<double> r(60, 0.0);
  r.resize(200, 300.0);
  const auto e = episodes_to_threshold(r);
  REQUIRE(e.has_value());
  CHECK(*e == 86);
}

TEST_CASE("episodes_to_threshold: a mean of exactly 150 never exceeds it") {
  CHECK_FALSE(episodes_to_threshold(std::vector<double>(500, 150.0)).has_value());
  CHECK(*episodes_to_threshold(std::vector<double>(500, 150.0), 50, 149.0) == 50);
}

TEST_CASE("episodes_to_threshold: never reached and shorter than the window") {
  CHECK_FALSE(episodes_to_threshold(std::vector<double>(300, 100.0)).has_value());
  // 49 great episodes are not a 50-episode average.
  CHECK_FALSE(episodes_to_threshold(std::vector<double>(49, 1000.0)).has_value());
  CHECK(*episodes_to_threshold(std::vector<double>(50, 1000.0)) == 50);
  CHECK_FALSE(episodes_to_threshold({}).has_value());
}

TEST_CASE("episodes_to_threshold: window and threshold are parameters") {
  // Window 2, threshold 10: episodes 1-2 average 15.
  CHECK(*episodes_to_threshold({0.0, 30.0, 0.0, 0.0}, 2, 10.0) == 2);
  // Returns 2e: the 50-mean at e is 2e - 49, first above 150 at e = 100.
  std::vector<double> r;
  for (int i = 1; i <= 120; ++i) r.push_back(2.0 * i);
  CHECK(*episodes_to_threshold(r) == 100);
  CHECK(*episodes_to_threshold(r, 10, 150.0) == 80);  // mean of 2*(71..80) = 151
}

TEST_CASE("rolling_mean averages the episodes seen so far, then full windows") {
  const std::vector<double> m = rolling_mean({2.0, 4.0, 6.0, 8.0}, 2);
  REQUIRE(m.size() == 4);
  CHECK(m[0] == 2.0);
  CHECK(m[1] == 3.0);
  CHECK(m[2] == 5.0);
  CHECK(m[3] == 7.0);
  const std::vector<double> w = rolling_mean(ramp(1, 5), 10);
  CHECK(w[4] == doctest::Approx(3.0));
  CHECK(rolling_mean({}, 50).empty());
}

TEST_CASE("count_names counts only the listed names, in list order") {
  const std::vector<std::string> eps = {"2x32-relu", "3x64-tanh", "2x32-relu", "9x9-odd"};
  const std::vector<std::size_t> c = count_names(eps, {"3x64-tanh", "2x32-relu", "4x128-lrelu"});
  REQUIRE(c.size() == 3);
  CHECK(c[0] == 1);
  CHECK(c[1] == 2);
  CHECK(c[2] == 0);
}

TEST_CASE("a NaN return makes the metrics over it NaN instead of skipping it") {
  std::vector<double> r(150, 100.0);
  r[120] = std::nan("");
  CHECK(std::isnan(peak_return(r)));
  CHECK(std::isnan(final_return_stats(r).mean));
  CHECK(final_return_stats(r, 20).mean == 100.0);  // window 131..150 does not hold it
}
