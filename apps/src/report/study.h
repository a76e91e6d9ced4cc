// The disk side of a study's report (issue #13): reads the scenario
// directories `nasdqn study` wrote (each keeps its own full report): the
// runs under DIR/<scenario>/runs/, or where those are gone (committed
// reference summaries, scenarios run on other machines and copied in) the
// per-run metrics in DIR/<scenario>/summary.json; and writes DIR/study.md, DIR/study.csv, DIR/study.html and
// DIR/figures/performance_profile_<scenario>.svg. Everything between the
// reading and the writing is pure (study_contents.h, study_report.h).
#pragma once

#include <string>
#include <vector>

namespace nasdqn_app {

// false with *error when a scenario's runs or config.json cannot be read,
// a scenario has no runs, or an output cannot be written. Each file is
// replaced atomically, so a crash keeps the previous report.
// DIR/<name> holds run files under runs/, or no runs/ and a summary.json.
bool study_scenario_present(const std::string& dir, const std::string& name);

bool build_study_report(const std::string& dir, const std::vector<std::string>& scenarios, std::string* error);

}  // namespace nasdqn_app
