// New agents' runs beside the summaries of agents run before: one report
// over both. A directory (a run directory, or a study's scenario folder)
// may hold runs/ with its config.json, and a summary.json from an earlier
// report of other runs (a committed reference study, a scenario run on
// another machine). The summary's runs of the agents that have no run file
// in runs/ and that config.json does not name ("agents") are kept and join
// the report; every other summary run is replaced by what runs/ holds: the
// run files win, so a report rebuilt over its own summary.json changes
// nothing, and an agent whose runs are there is never shown twice.
//
// The two must be one experiment: their configurations (config.json for
// the runs, summary.json's "config" for the kept runs) must agree on every
// parameter but "agents", "seeds" and the parameters only the new agents
// read (the prefixes grow., deploy., race. and select.), which may be
// absent from one or differ; and the summary must have been judged with
// the report's windows, threshold and bootstrap. Otherwise the report is
// refused with one line naming the difference.
//
// Pure: contents in, contents out; kept_summaries.h reads the files.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/report_contents.h"
#include "report/summary_parse.h"

namespace nasdqn_app {

using ConfigMembers = std::vector<std::pair<std::string, std::string>>;

// The member's value, or null when the configuration has none.
const std::string* value_of(const ConfigMembers& config, const std::string& key);
// The non-empty items of a comma list ("race,random-race"); none for null.
std::vector<std::string> comma_items(const std::string* list);

// A parameter only the new agents (grow, race, random-race) read, which the
// agents of an earlier study never looked at.
bool is_new_agent_parameter(const std::string& key);

// The first difference that keeps the two configurations from being one
// experiment, as one line ("dqn.gamma is 0.9 in config.json (the runs) and
// 0.99000001 in summary.json"; `runs_side` names the first); "" when they
// agree.
std::string config_conflict(const ConfigMembers& runs_config, const ConfigMembers& summary_config,
                            const std::string& runs_side = "config.json (the runs)");

// The first of the summary's judging parameters (windows, threshold,
// bootstrap) that is not the report's, as one line; "" when all agree.
std::string judging_conflict(const SummaryRuns& summary, const ReportOptions& options);

// The summary's runs that join the report: each (agent, seed) with no run
// in `runs` and not promised by config.json (its "agents" x its "seeds",
// comma lists). So a study may add agents to a summary, or seeds to an
// agent it holds.
std::vector<RunMetrics> kept_summary_runs(const SummaryRuns& summary, const std::vector<RunData>& runs,
                                          const ConfigMembers& runs_config);

// The configuration the combined report states: config.json's members in
// its order, with "agents" and "seeds" listing every agent and seed of the
// report, then the new agents' parameters that only the summary has. A
// new-agent parameter in both is stated as config.json has it (the runs'
// value; a kept agent that read it would have read the summary's).
ConfigMembers combined_config(const ConfigMembers& runs_config, const ConfigMembers& summary_config,
                              const std::vector<RunMetrics>& all_runs);

// One sentence for the report's warnings naming the kept agents and what
// the report cannot show for them.
std::string kept_runs_note(const std::vector<RunMetrics>& kept);

}  // namespace nasdqn_app
