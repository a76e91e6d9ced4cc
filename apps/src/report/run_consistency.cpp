// The three files of one run against each other. Each file can be well
// formed on its own and still disagree with the others after damage (a
// digit changed into another valid one, a file restored from another run);
// the run loop writes them so that they always agree (run/run_csv.cpp
// flushes an episode's row before the decision that follows it,
// run/run_one.cpp writes run.json last).
#include <cmath>

#include "report/run_reader.h"
#include "common/run_files.h"

namespace nasdqn_app {
namespace {

// Episode e (1-based) is played by the network the decisions before it
// left: the first decision's previous until the first switch, then each
// switch's chosen. Warns about the first episode that ran another one.
void check_architectures(const RunData& run, const std::string& stem, std::vector<std::string>* warnings) {
  for (const DecisionRow& d : run.decisions) {
    if (d.previous.empty() || d.chosen.empty()) return;  // a file without those columns
  }
  std::string network = run.decisions.front().previous;
  std::size_t next = 0, disagree = 0, first = 0;
  std::string first_ran, first_expected;
  for (std::size_t e = 1; e <= run.arch.size(); ++e) {
    while (next < run.decisions.size() && run.decisions[next].episode < e) {
      const DecisionRow& d = run.decisions[next++];
      network = d.switched ? d.chosen : d.previous;
    }
    const std::string& ran = run.arch[e - 1];
    if (ran.empty() || ran == network) continue;
    if (disagree++ == 0) {
      first = e;
      first_ran = ran;
      first_expected = network;
    }
  }
  if (disagree == 0) return;
  warnings->push_back(stem + ": episode " + std::to_string(first) + " ran " + first_ran +
                      ", the decisions file says " + first_expected +
                      (disagree > 1 ? " (" + std::to_string(disagree) + " episodes disagree)" : std::string()));
}

}  // namespace

void check_run_consistency(RunData* run) {
  const std::string stem = run_stem(run->agent, run->seed);
  if (run->has_episodes && run->has_decisions && !run->decisions.empty()) {
    const unsigned last = run->decisions.back().episode;
    if (last > run->returns.size()) {
      run->warnings.push_back(stem + ": the decisions file has an update after episode " + std::to_string(last) +
                              ", the episodes file ends at episode " + std::to_string(run->returns.size()));
    }
    check_architectures(*run, stem, &run->warnings);
  }
  if (run->has_run_json && run->has_decisions && std::isfinite(run->summary.switches)) {
    std::size_t switched = 0;
    for (const DecisionRow& d : run->decisions) switched += d.switched ? 1 : 0;
    if (static_cast<double>(switched) != run->summary.switches) {
      // summary.switches is a whole number >= 0 (parse_run_json_text).
      const auto said = static_cast<unsigned long long>(run->summary.switches);
      run->warnings.push_back(stem + ": run.json says " + std::to_string(said) + " switches, the decisions file has " +
                              std::to_string(switched));
    }
  }
}

}  // namespace nasdqn_app
