// The study report's writers on hand-made contents (no runs, no DP): the
// performance profile's range, P(A beats B) with its interval in the
// tables, the threshold named per scenario.
#include <doctest/doctest.h>

#include <string>

#include "report/study_contents.h"
#include "report/study_report.h"

using namespace nasdqn_app;

namespace {

// Two agents with final means given per run, the yardstick's optimum 50.
ScenarioResult swingup_like() {
  std::vector<RunMetrics> runs;
  const double nas[] = {-25.0, 10.0, 40.0}, medium[] = {30.0, 45.0, 50.0};
  for (unsigned k = 0; k < 3; ++k) {
    for (const char* agent : {"nas", "medium"}) {
      RunMetrics m;
      m.agent = agent;
      m.seed = k + 1;
      m.episodes = 300;
      m.final_mean = agent[0] == 'n' ? nas[k] : medium[k];
      runs.push_back(m);
    }
  }
  ReportOptions options;
  options.bootstrap.resamples = 500;
  options.metrics.threshold = 37.5;
  options.threshold_note = "75% of optimal";
  Yardstick y;
  y.optimal = 50.0;
  y.known = true;
  return scenario_result_of("swingup", report_from_metrics(runs, {}, options), y);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("study report: a run below zero widens the performance profile's range") {
  const ScenarioResult s = swingup_like();
  const std::string svg = performance_profile_svg(s);
  // -25 of 50 is -50% of optimal: the axis reaches below zero (a range
  // fixed at 0..100% had no negative tick and dropped that run).
  CHECK(contains(svg, ">-20<"));
  CHECK(contains(svg, ">-40<"));
  CHECK(contains(svg, ">100<"));
}

TEST_CASE("study report: the pair table, the threshold, the IQM table") {
  StudyContents study;
  study.scenarios.push_back(swingup_like());
  const ScenarioResult& s = study.scenarios[0];
  REQUIRE(s.pairs.size() == 1);  // nas vs medium only
  CHECK(s.pairs[0].p == doctest::Approx(1.0 / 9.0));  // of the 9 pairs only 40 > 30
  CHECK(s.pairs[0].ci_lo <= s.pairs[0].p);
  CHECK(s.pairs[0].p <= s.pairs[0].ci_hi);
  const std::string md = study_markdown(study);
  CHECK(contains(md, "exceeds 37.5 (75% of optimal)"));
  CHECK(contains(md, "| nas | medium | 0.11 ["));
  CHECK(contains(md, "The same, as interquartile means (IQM) over the seeds:"));
  CHECK_FALSE(contains(md, "No pair to compare"));
}
