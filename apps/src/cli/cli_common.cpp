#include "cli/cli_common.h"

#include <cstdio>

#include "run/agents.h"
#include "common/param_table.h"
#include "common/text_parse.h"

namespace nasdqn_app {

int usage_error(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "nasdqn %s: %s\n", command.c_str(), message.c_str());
  return kExitUsage;
}

Args::Args(int argc, char** argv, int first) {
  for (int k = first; k < argc; ++k) items_.emplace_back(argv[k]);
}

bool Args::option(const std::string& name, std::string* value, bool* missing) {
  *missing = false;
  if (done()) return false;
  const std::string& item = items_[pos_];
  if (item == name) {
    ++pos_;
    if (done()) {
      *missing = true;
      return true;
    }
    *value = items_[pos_++];
    return true;
  }
  if (item.size() > name.size() && item.compare(0, name.size(), name) == 0 && item[name.size()] == '=') {
    *value = item.substr(name.size() + 1);
    ++pos_;
    return true;
  }
  return false;
}

bool Args::flag(const std::string& name) {
  if (!done() && items_[pos_] == name) {
    ++pos_;
    return true;
  }
  return false;
}

bool parse_count(const std::string& name, const std::string& text, std::uint32_t* out, std::string* error) {
  std::uint32_t v = 0;
  if (!parse_u32(text, &v)) {
    *error = name + " takes a positive whole number, got '" + text + "'";
    return false;
  }
  if (v == 0) {
    *error = name + " must be at least 1, got " + text;
    return false;
  }
  *out = v;
  return true;
}

bool parse_seeds(const std::string& text, std::vector<std::uint64_t>* out, std::string* error) {
  out->clear();
  if (text.find(',') == std::string::npos) {
    std::uint32_t n = 0;
    if (!parse_count("--seeds", text, &n, error)) return false;
    for (std::uint32_t k = 1; k <= n; ++k) out->push_back(k);
    return true;
  }
  std::vector<std::string> items;
  if (!split_list(text, &items)) {
    *error = "--seeds: malformed list '" + text + "'";
    return false;
  }
  for (const std::string& item : items) {
    std::uint64_t v = 0;
    if (!parse_u64(item, &v)) {
      *error = "--seeds: '" + item + "' is not a seed (a whole number >= 0)";
      return false;
    }
    for (std::uint64_t seen : *out) {
      if (seen == v) {
        *error = "--seeds lists seed " + item + " twice";
        return false;
      }
    }
    out->push_back(v);
  }
  return true;
}

bool parse_experiment_option(Args& args, ExperimentOptions* o, bool* handled, std::string* error) {
  *handled = true;
  std::string v;
  bool missing = false;
  auto need = [&](const char* name) {
    if (missing) *error = std::string(name) + " needs a value";
    return !missing;
  };
  if (args.option("--agents", &v, &missing) || args.option("--agent", &v, &missing)) {
    if (!need("--agents")) return false;
    if (!split_list(v, &o->agents)) {
      *error = "--agents: malformed list '" + v + "'";
      return false;
    }
    for (const std::string& a : o->agents) {
      if (!is_known_agent(a)) {
        *error = "unknown agent '" + a + "' (" + known_agent_names() + ")";
        return false;
      }
    }
    return true;
  }
  if (args.option("--seeds", &v, &missing)) {
    return need("--seeds") && parse_seeds(v, &o->seeds, error);
  }
  if (args.option("--seed", &v, &missing)) {  // one explicit seed
    std::uint64_t seed = 0;
    if (!need("--seed")) return false;
    if (!parse_u64(v, &seed)) {
      *error = "--seed: '" + v + "' is not a seed (a whole number >= 0)";
      return false;
    }
    o->seeds = {seed};
    return true;
  }
  if (args.option("--episodes", &v, &missing)) {
    return need("--episodes") && parse_count("--episodes", v, &o->base.total_episodes, error);
  }
  if (args.option("--interval", &v, &missing)) {
    return need("--interval") && parse_count("--interval", v, &o->base.interval_episodes, error);
  }
  if (args.option("--jobs", &v, &missing)) {
    std::uint32_t jobs = 0;
    if (!need("--jobs") || !parse_count("--jobs", v, &jobs, error)) return false;
    o->jobs = jobs;
    return true;
  }
  if (args.option("--out", &v, &missing)) {
    if (!need("--out")) return false;
    if (v.empty()) {
      *error = "--out needs a directory";
      return false;
    }
    o->out_dir = v;
    return true;
  }
  if (args.option("--set", &v, &missing)) {
    return need("--set") && apply_set_arg(o->base, v, error);
  }
  if (args.flag("--force")) {
    o->force = true;
    return true;
  }
  *handled = false;
  return true;
}

nasdqn::TrainerConfig run_config(const nasdqn::TrainerConfig& base, const std::string& agent, std::uint64_t seed) {
  nasdqn::TrainerConfig c = base;
  apply_agent(agent, &c);
  c.seed = seed;
  return c;
}

std::string config_json(const ExperimentOptions& o) {
  std::string agents, seeds;
  for (const std::string& a : o.agents) agents += (agents.empty() ? "" : ",") + a;
  for (std::uint64_t s : o.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(s);
  return "{\n  \"agents\": \"" + agents + "\",\n  \"seeds\": \"" + seeds + "\",\n" +
         params_json_members(o.base, "  ") + "\n}\n";
}

}  // namespace nasdqn_app
