// The claim rules (report_claims.h) on crafted per-run metrics.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "report/report_claims.h"
#include "report/report_summaries.h"

using namespace nasdqn_app;

namespace {

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

// --- claims on crafted runs --------------------------------------------------

RunMetrics run(const std::string& agent, unsigned seed, double final_mean, double final_std, double ett,
               double train, double sw) {
  RunMetrics m;
  m.agent = agent;
  m.seed = seed;
  m.episodes = 2000;
  m.final_mean = final_mean;
  m.final_std = final_std;
  m.peak = final_mean + 10.0;
  if (ett > 0.0) m.episodes_to_threshold = static_cast<std::size_t>(ett);
  m.train_seconds = train;
  m.switch_seconds = sw;
  return m;
}

// Three seeds per agent; `values` are the per-seed final means.
void add(std::vector<RunMetrics>* runs, const std::string& agent, std::vector<double> means, double stdev,
         double ett, double train, double sw) {
  for (unsigned k = 0; k < means.size(); ++k) runs->push_back(run(agent, k + 1, means[k], stdev + k, ett, train + k, sw));
}

std::vector<RunMetrics> paper_like_runs() {
  std::vector<RunMetrics> r;
  add(&r, "nas", {200, 210, 205}, 5.0, 100, 100.0, 1.0);
  add(&r, "random", {150, 140, 145}, 20.0, 1000, 98.0, 1.0);
  add(&r, "small", {100, 110, 105}, 20.0, 300, 50.0, 0.0);
  add(&r, "medium", {150, 160, 155}, 20.0, 250, 80.0, 0.0);
  add(&r, "large", {50, 60, 55}, 20.0, 0, 99.0, 0.0);  // never reaches the threshold
  return r;
}

const ClaimResult& claim(const std::vector<ClaimResult>& claims, const char* id) {
  for (const ClaimResult& c : claims) {
    if (c.id == id) return c;
  }
  FAIL("no claim " << id);
  return claims.front();
}

std::vector<ClaimResult> judge(const std::vector<RunMetrics>& runs) {
  return judge_claims(summarise_agents(runs, BootstrapConfig{}), ClaimRules{});
}

}  // namespace

TEST_CASE("claims: paper-like runs support all four claims") {
  const std::vector<ClaimResult> c = judge(paper_like_runs());
  for (const char* id : {"a", "b", "c", "d"}) {
    INFO(claim(c, id).evidence);
    CHECK(claim(c, id).verdict == Verdict::kSupported);
  }
  // The never-converging large agent gives only a lower bound on the speed-up.
  CHECK(contains(claim(c, "b").evidence, "speed-up >= "));
}

TEST_CASE("claims: contrary runs are reported as not supported") {
  std::vector<RunMetrics> r = paper_like_runs();
  for (RunMetrics& m : r) {
    if (m.agent == "medium") m.final_mean += 100.0;                          // medium now beats nas
    if (m.agent == "random") m.episodes_to_threshold = 500;                  // only 5x slower
    if (m.agent == "small") m.final_std = 1.0;                               // small steadier than nas
    if (m.agent == "nas") m.switch_seconds = 10.0;                           // 10% of training time
  }
  const std::vector<ClaimResult> c = judge(r);
  for (const char* id : {"a", "b", "c", "d"}) {
    INFO(claim(c, id).evidence);
    CHECK(claim(c, id).verdict == Verdict::kNotSupported);
  }
}

TEST_CASE("claims: overlapping seeds, missing agents and single runs are inconclusive") {
  std::vector<RunMetrics> r = paper_like_runs();
  // medium {204, 206, 190} vs nas {200, 210, 205}: nas mean higher, but
  // P(beat) = 6/9 < 0.75.
  const double medium[] = {204, 206, 190};
  for (RunMetrics& m : r) {
    if (m.agent == "medium") m.final_mean = medium[m.seed - 1];
  }
  std::vector<ClaimResult> c = judge(r);
  CHECK(claim(c, "a").verdict == Verdict::kInconclusive);
  CHECK(claim(c, "a").qualifier == "differences within seed noise");

  std::vector<RunMetrics> no_large;
  for (const RunMetrics& m : paper_like_runs()) {
    if (m.agent != "large") no_large.push_back(m);
  }
  c = judge(no_large);
  for (const char* id : {"a", "b", "c", "d"}) {
    CHECK(claim(c, id).verdict == Verdict::kInconclusive);
    CHECK(claim(c, id).qualifier == "agent large not run");
  }
  CHECK(claim_line(claim(c, "a")).find("inconclusive (agent large not run)") != std::string::npos);

  std::vector<RunMetrics> one_seed;
  for (const RunMetrics& m : paper_like_runs()) {
    if (m.seed == 1) one_seed.push_back(m);
  }
  c = judge(one_seed);
  CHECK(claim(c, "a").verdict == Verdict::kInconclusive);  // 1 run per agent cannot support

  std::vector<RunMetrics> nas_never;
  for (RunMetrics m : paper_like_runs()) {
    if (m.agent == "nas") m.episodes_to_threshold.reset();
    nas_never.push_back(m);
  }
  CHECK(claim(judge(nas_never), "b").verdict == Verdict::kNotSupported);
}
