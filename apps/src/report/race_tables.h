// The study report's tables about choosing among candidates: how a race
// went (promotions, what a promotion cost, how far the watching
// challengers lag the acting incumbent, whether the network it deployed
// was the best of its final candidates on the report's evaluation), what
// cheaper choices among the same final candidates would have given
// (race_record.h's rules, against the scenario's best fixed network) and
// the return-cost Pareto set of every final candidate. For the agents
// whose runs keep their candidates: race, random-race and grow.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // empty: nothing to show
};

// The share of the return range the cost-weighted rule gives the best
// candidate's whole cost (cost_weight_rule), and the smallest-within
// rule's percentage.
constexpr double kCostRuleShare = 0.02;
constexpr double kSmallestWithinPercent = 2.0;

// One shape of an agent's return-cost Pareto set: the mean greedy return,
// on the report's 100 states, of the runs that ended with it as a candidate.
struct ParetoShape {
  std::string arch;
  double macs = 0.0;
  double mean_greedy = 0.0;
  std::size_t runs = 0;
};
// Cheapest first; empty for an agent whose runs kept no candidates.
std::vector<ParetoShape> pareto_shapes(const ReportContents& report, const std::string& agent);

TextTable race_course_table(const ReportContents& report);
TextTable cheaper_choice_table(const ReportContents& report);
TextTable pareto_table(const ReportContents& report);

// What each table's numbers are, for the line above it.
extern const char* const kRaceCourseNote;
extern const char* const kCheaperChoiceNote;
extern const char* const kParetoNote;

}  // namespace nasdqn_app
