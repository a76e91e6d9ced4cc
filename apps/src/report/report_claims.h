// The paper's four headline claims, each judged against the runs at hand by
// a rule written down here and printed in the report next to the verdict,
// so a reader can check every verdict from the numbers beside it.
//
// The rules are deliberately symmetric in spirit: a claim is "supported"
// only when the runs agree with it beyond seed noise, "not supported" when
// they contradict it, and "inconclusive" otherwise. They do not know which
// answer the paper hoped for.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "report/report_summaries.h"

namespace nasdqn_app {

enum class Verdict { kSupported, kNotSupported, kInconclusive };

// "supported", "not supported", "inconclusive".
const char* verdict_text(Verdict v);

struct ClaimRules {
  // "Better" needs both a better mean and P(better) >= p_support over all
  // (nas run, other run) pairs; "worse" needs a mean that is not better and
  // P(better) <= p_refute. Anything between is within seed noise.
  double p_support = 0.75;
  double p_refute = 0.5;
  // "Supported" also needs at least this many runs per agent: with one run
  // per agent P(better) is 0 or 1 and says nothing about seeds.
  std::size_t min_runs = 2;
  // Claim (b): "about N times faster" is read as "at least about N times":
  // a speed-up ratio from N / speedup_tolerance upward holds.
  double fixed_speedup = 3.0;
  double random_speedup = 10.0;
  double speedup_tolerance = 1.5;
  // Claim (d): switching may take at most this fraction of NAS-DQN's
  // training time, and NAS-DQN's mean training time may exceed Random-NAS's
  // and the slowest fixed agent's by at most this factor.
  double max_switch_fraction = 0.05;
  double max_time_ratio = 1.10;
};

struct ClaimResult {
  std::string id;          // "a", "b", "c", "d"
  std::string claim;       // the paper's claim in one sentence
  Verdict verdict = Verdict::kInconclusive;
  std::string qualifier;   // e.g. "agent large not run"; may be empty
  std::string evidence;    // the numbers behind the verdict, plain language
  std::string rule;        // how the verdict follows from them
};

std::vector<ClaimResult> judge_claims(const std::vector<AgentSummary>& agents, const ClaimRules& rules);

// "supported", or "inconclusive (agent large not run)".
std::string verdict_phrase(const ClaimResult& c);

// "(a) NAS-DQN beats ...: supported. <evidence>"
std::string claim_line(const ClaimResult& c);

}  // namespace nasdqn_app
