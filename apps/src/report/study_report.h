// The report of a study (issue #13): DIR/study.md, DIR/study.csv,
// DIR/study.html and DIR/figures/performance_profile_<scenario>.svg, from
// the scenario directories `nasdqn study` wrote (each keeps its own full
// report). Per scenario: the yardstick (optimal, zero-torque and
// random-action returns), a headline table per agent (final and greedy
// means with 95% bootstrap CIs, as % of optimal too, IQM, episodes to
// threshold, the post-switch dip, train seconds), P(A beats B) for the
// pairs that matter, a performance profile, and the paper's claims per
// transfer mode.
#pragma once

#include <string>
#include <vector>

#include "report/study_contents.h"

namespace nasdqn_app {

bool build_study_report(const std::string& dir, const std::vector<std::string>& scenarios, std::string* error);

// The writers, each from the assembled contents only.
std::string study_markdown(const StudyContents& study);
std::string study_csv(const StudyContents& study);
std::string study_html(const StudyContents& study, const std::vector<std::string>& profile_svgs);
// Fraction of a scenario's runs per agent whose final mean reaches x, for
// x in percent of optimal (raw return when the yardstick is unknown).
std::string performance_profile_svg(const ScenarioResult& scenario);

}  // namespace nasdqn_app
