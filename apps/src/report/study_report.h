// The text of a study's report, from its assembled contents
// only: study.md, study.csv, study.html and the performance profiles
// (study.h reads the scenarios and writes the files). Per scenario: the
// yardstick (optimal, zero-torque and random-action returns), a headline
// table per agent (final and greedy means with 95% bootstrap CIs, as % of
// optimal too, IQM, episodes to threshold, the post-switch dip, train
// seconds), the deployed policies' cost per action (cost_plane.h), P(A
// beats B) for the pairs that matter, a performance profile, and the
// paper's claims per transfer mode.
#pragma once

#include <string>
#include <vector>

#include "report/study_contents.h"

namespace nasdqn_app {

// The writers, each from the assembled contents only.
std::string study_markdown(const StudyContents& study);
std::string study_csv(const StudyContents& study);
std::string study_html(const StudyContents& study, const std::vector<std::string>& profile_svgs);
// Fraction of a scenario's runs per agent whose final mean reaches x, for
// x in percent of optimal (raw return when the yardstick is unknown).
std::string performance_profile_svg(const ScenarioResult& scenario);
// The scenario's return against cost per action (cost_plane.h), y in % of
// its optimum where the yardstick is known; study.html inlines the same.
std::string cost_plane_svg(const ScenarioResult& scenario);

}  // namespace nasdqn_app
