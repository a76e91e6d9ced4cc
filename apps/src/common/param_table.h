// Every library hyperparameter by name, for `--set name=value` and for
// DIR/config.json: text forms of the library's field table
// (nasdqn/config_fields.h), so the CLI, the config file, --help and the
// checkpoint can never disagree about what exists.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/config_fields.h"
#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct ParamInfo {
  std::string name;   // e.g. "dqn.gamma"
  std::string help;   // one line, with the default
};

// All settable names, in a stable order.
std::vector<ParamInfo> list_params();

// Sets one parameter from text. false (and *error) for an unknown name or a
// malformed value; range checks are the library's (trainer_config_validate).
bool set_param(nasdqn::TrainerConfig& config, const std::string& name, const std::string& value,
               std::string* error);

// "name=value" form of --set.
bool apply_set_arg(nasdqn::TrainerConfig& config, const std::string& arg, std::string* error);

// The current value of a parameter as text (exact float round trip).
std::string get_param(const nasdqn::TrainerConfig& config, const std::string& name);

// The words an enum parameter takes, as "a, b or c" ("pendulum, cartpole or
// mountaincar" for "plant"); "" for a parameter that is not an enum.
std::string param_words(const std::string& name);

// An activation by its name in --set and config.json: relu, tanh,
// leaky_relu (or lrelu).
bool parse_activation(const std::string& s, nasdqn::Activation* out);

// A shape by the name nasdqn::arch_name writes: "3x64-relu", "2x16-tanh".
bool parse_arch_name(const std::string& s, nasdqn::ArchConfig* out);

// Whether config.json holds `field` for a run of `config` (its in_file rule).
bool param_in_file(const nasdqn::TrainerConfig& config, const nasdqn::ConfigField& field);

// All parameters as "name": value JSON members (no braces), one per line.
std::string params_json_members(const nasdqn::TrainerConfig& config, const std::string& indent);

}  // namespace nasdqn_app
