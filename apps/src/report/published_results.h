// Published DQN results on the Gymnasium environments the built-in plants
// follow: the yardstick from outside the project that a report of such a
// plant shows beside its own agents. Each is the mean return of the final
// policy as its source reports it.
#pragma once

#include <string>
#include <vector>

namespace nasdqn_app {

struct PublishedResult {
  std::string source;   // who measured it, and where it is written
  std::string steps;    // environment steps of the training
  std::string network;  // the network and optimiser
  double mean = 0.0;
  double std = 0.0;     // across seeds (as the source gives it)
};

// The results for a Gymnasium id ("CartPole-v1"); none for another.
std::vector<PublishedResult> published_dqn_results(const std::string& gymnasium_id);

// What the table is, under its title.
constexpr const char* kPublishedNote =
    "The mean return of the final policy as each source reports it, for the Gymnasium environment this plant "
    "follows: trained by other code with another network and optimiser, for the steps given, and evaluated on "
    "other start states; a yardstick from outside the project beside greedy_mean above, not a run of this one.";

// The report's table of them: source, steps, network, mean ± std.
std::vector<std::string> published_table_header();
std::vector<std::vector<std::string>> published_table_rows(const std::vector<PublishedResult>& results);

}  // namespace nasdqn_app
