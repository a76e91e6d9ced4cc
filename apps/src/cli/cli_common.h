// Command-line plumbing shared by the subcommands: a tiny argument cursor,
// the experiment options common to `run` and `train`, and the bad-input
// convention (one line on stderr naming the problem, exit code 2, nothing
// written).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// Prints "nasdqn <command>: <message>" and returns kExitUsage.
int usage_error(const std::string& command, const std::string& message);

// Walks argv; options are "--name value" or "--name=value".
class Args {
 public:
  Args(int argc, char** argv, int first);
  bool done() const { return pos_ >= items_.size(); }
  const std::string& peek() const { return items_[pos_]; }
  std::string take() { return items_[pos_++]; }
  // If the next item is option `name`, consumes it and its value.
  // *missing is set when the option is present without a value.
  bool option(const std::string& name, std::string* value, bool* missing);
  bool flag(const std::string& name);

 private:
  std::vector<std::string> items_;
  std::size_t pos_ = 0;
};

// Options of `run` and `train` that shape the trainer configuration.
struct ExperimentOptions {
  std::vector<std::string> agents;
  std::vector<std::uint64_t> seeds;
  nasdqn::TrainerConfig base;  // episodes, interval and --set applied
  std::string out_dir = "results";
  unsigned jobs = 0;           // 0: all hardware threads
  bool force = false;
};

// Parses --agents, --seeds, --episodes, --interval, --set (repeatable),
// --out, --jobs, --force. Unknown options are errors. On failure returns
// false with *error set.
bool parse_experiment_option(Args& args, ExperimentOptions* opts, bool* handled, std::string* error);

// A positive count ("0 or below" and malformed text are errors).
bool parse_count(const std::string& name, const std::string& text, std::uint32_t* out, std::string* error);

// "3" -> 1..3; "1,5,9" -> those seeds.
bool parse_seeds(const std::string& text, std::vector<std::uint64_t>* out, std::string* error);

// config.json text for a set of runs.
std::string config_json(const ExperimentOptions& opts);

// The configuration of one run: base + agent + seed.
nasdqn::TrainerConfig run_config(const nasdqn::TrainerConfig& base, const std::string& agent, std::uint64_t seed);

}  // namespace nasdqn_app
