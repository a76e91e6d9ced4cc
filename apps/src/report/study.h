// The disk side of a study's report: reads the scenario
// directories `nasdqn study` wrote (each keeps its own full report): the
// runs under DIR/<scenario>/runs/ with the runs the summary.json beside
// them keeps (new agents' runs beside committed summaries, combine.h), or
// where there are no runs (committed reference summaries, scenarios run on
// other machines and copied in) the per-run metrics in
// DIR/<scenario>/summary.json alone; and writes DIR/study.md,
// DIR/study.csv, DIR/study.html, DIR/figures/performance_profile_<scenario>.svg
// and DIR/figures/cost_plane_<scenario>.svg. Everything between the
// reading and the writing is pure (study_contents.h, study_report.h).
#pragma once

#include <string>
#include <vector>

namespace nasdqn_app {

// DIR/<name> holds run files under runs/ or a summary.json.
bool study_scenario_present(const std::string& dir, const std::string& name);

// false with *error when a scenario's runs or config.json cannot be read,
// a scenario has no runs, its runs and the summary.json beside them cannot
// be combined (combine.h), or an output cannot be written. Each file is
// replaced atomically, so a crash keeps the previous report.
bool build_study_report(const std::string& dir, const std::vector<std::string>& scenarios, std::string* error);

}  // namespace nasdqn_app
