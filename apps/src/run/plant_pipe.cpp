// The plant-over-a-pipe protocol (plant_pipe.h): the header, the lines of
// an episode and their answers.
#include "run/plant_pipe.h"

#include <set>

#include "common/text_parse.h"
#include "host/host.h"

namespace nasdqn_app {
namespace {

// "reset 0.1 0 ..." -> "reset" and "0.1 0 ...".
void split_word(const std::string& line, std::string* word, std::string* rest) {
  const std::size_t space = line.find_first_of(" \t");
  *word = line.substr(0, space);
  *rest = space == std::string::npos ? "" : line.substr(space + 1);
}

bool bad(PlantPipe& pipe, const std::string& what) {
  pipe.error = "plant line " + std::to_string(pipe.line_number) + ": " + what;
  pipe.bad_line = true;
  return false;
}

// The next line; false at the end of input (pipe.ended) or when a stop
// signal interrupted the read.
bool next_line(PlantPipe& pipe, std::string* line) {
  if (!nasdqn_host::read_stdin_line(line)) {
    pipe.ended = true;
    return false;
  }
  pipe.line_number += 1;
  return true;
}

bool answer(PlantPipe& pipe, const std::string& line) {
  if (nasdqn_host::write_stdout_line(line)) return true;
  pipe.error = "cannot write to standard output (the plant has gone)";
  return false;
}

// The answer an ended episode is owed, when it is owed.
bool settle(PlantPipe& pipe, const char* word) {
  if (!pipe.owes_answer) return true;
  pipe.owes_answer = false;
  return answer(pipe, word);
}

std::string action_line(std::uint32_t action, const float* q, std::uint32_t actions) {
  std::string s = "action " + std::to_string(action);
  if (q != nullptr) {
    s += " q";
    for (std::uint32_t a = 0; a < actions; ++a) s += " " + format_float(q[a]);
  }
  return s;
}

// `n` finite observation values.
bool parse_observation(PlantPipe& pipe, const std::string& text, std::uint32_t n, std::vector<float>* values) {
  if (!parse_number_line(text, values)) return bad(pipe, "not a list of numbers: '" + text + "'");
  if (values->size() != n) {
    return bad(pipe, std::to_string(values->size()) + " observation values, the plant declared " + std::to_string(n));
  }
  for (const float v : *values) {
    if (!(v - v == 0.0f)) return bad(pipe, "an observation value is NaN or Inf");
  }
  return true;
}

struct StepLine {
  float reward = 0.0f;
  bool terminated = false;
  bool truncated = false;
  std::vector<float> observation;
};

bool parse_flag(const std::string& text, bool* out) {
  if (text == "0" || text == "1") {
    *out = text == "1";
    return true;
  }
  return false;
}

// "step <reward> <terminated> <truncated> <observation...>", the reward
// within the declared range.
bool parse_step(PlantPipe& pipe, const std::string& rest, std::uint32_t n, StepLine* out) {
  std::string reward, terminated, truncated, tail, rest2, rest3;
  split_word(rest, &reward, &rest2);
  split_word(rest2, &terminated, &rest3);
  split_word(rest3, &truncated, &tail);
  if (!parse_f32(reward, &out->reward) || !(out->reward - out->reward == 0.0f)) {
    return bad(pipe, "the reward '" + reward + "' is not a finite number");
  }
  if (out->reward < pipe.plant.reward_min || out->reward > pipe.plant.reward_max) {
    return bad(pipe, "the reward " + reward + " lies outside the declared reward_min=" +
                         format_float(pipe.plant.reward_min) + ", reward_max=" + format_float(pipe.plant.reward_max));
  }
  if (!parse_flag(terminated, &out->terminated) || !parse_flag(truncated, &out->truncated)) {
    return bad(pipe, "terminated and truncated must each be 0 or 1");
  }
  return parse_observation(pipe, tail, n, &out->observation);
}

// A line where a reset must come: "reset <observation>".
bool read_reset(PlantPipe& pipe, std::uint32_t n, std::vector<float>* observation, bool* ended) {
  std::string line, word, rest;
  *ended = !next_line(pipe, &line);
  if (*ended) return false;
  split_word(line, &word, &rest);
  if (word == "step") return bad(pipe, "a step before a reset (every episode starts with 'reset <observation>')");
  if (word != "reset") return bad(pipe, "unknown word '" + word + "' (reset or step)");
  return parse_observation(pipe, rest, n, observation);
}

// A line where a step must come.
bool read_step(PlantPipe& pipe, std::uint32_t n, StepLine* step, bool* ended) {
  std::string line, word, rest;
  *ended = !next_line(pipe, &line);
  if (*ended) return false;
  split_word(line, &word, &rest);
  if (word == "reset") return bad(pipe, "a reset in the middle of an episode (its last step ended nothing)");
  if (word != "step") return bad(pipe, "unknown word '" + word + "' (reset or step)");
  return parse_step(pipe, rest, n, step);
}

}  // namespace

bool read_plant_header(PlantPipe& pipe, std::vector<std::string>* settings) {
  std::string line, word, rest;
  if (!next_line(pipe, &line)) return bad(pipe, "end of input before the plant's header line");
  split_word(line, &word, &rest);
  if (word != "plant") return bad(pipe, "the first line must be the plant's header ('plant observations=N ...')");
  static const std::set<std::string> kKeys = {"observations", "actions",    "low",        "high",
                                              "probe_low",    "probe_high", "safe_action", "reward_min",
                                              "reward_max",   "horizon",    "solved_return"};
  static const char* const kRequired[] = {"observations", "actions", "low", "high", "reward_min", "reward_max",
                                          "horizon"};
  std::set<std::string> seen;
  std::string low, high;
  settings->assign(1, "plant=external");
  while (!rest.empty()) {
    std::string item, tail;
    split_word(rest, &item, &tail);
    rest = tail;
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos || kKeys.count(key) == 0u) {
      return bad(pipe, "header item '" + item + "' is not one of observations, actions, low, high, probe_low, "
                       "probe_high, safe_action, reward_min, reward_max, horizon, solved_return (as key=value)");
    }
    if (!seen.insert(key).second) return bad(pipe, "header names " + key + " twice");
    const std::string value = item.substr(eq + 1);
    if (key == "low") low = value;
    if (key == "high") high = value;
    settings->push_back("external." + key + "=" + value);
  }
  for (const char* key : kRequired) {
    if (seen.count(key) == 0u) return bad(pipe, std::string("the header lacks ") + key + "=");
  }
  // Each list has one value per observation: a short or a long one would
  // otherwise read as zeros or be cut.
  std::string observations;
  for (const std::string& kv : *settings) {
    if (kv.rfind("external.observations=", 0) == 0) observations = kv.substr(22);
  }
  const std::string prefix = "external.";
  for (const std::string& kv : *settings) {
    if (kv.rfind(prefix, 0) != 0) continue;
    const std::size_t eq = kv.find('=');
    const std::string key = kv.substr(prefix.size(), eq - prefix.size());
    if (key != "low" && key != "high" && key != "probe_low" && key != "probe_high") continue;
    std::size_t values = 1;
    for (const char c : kv.substr(eq + 1)) values += c == ',' ? 1u : 0u;
    if (std::to_string(values) != observations) {
      return bad(pipe, key + " has " + std::to_string(values) + " values, observations=" + observations);
    }
  }
  if (seen.count("probe_low") == 0u) settings->push_back("external.probe_low=" + low);
  if (seen.count("probe_high") == 0u) settings->push_back("external.probe_high=" + high);
  return true;
}

bool pipe_ready(PlantPipe& pipe, std::uint32_t episodes_done, bool training_done) {
  if (!training_done) return answer(pipe, "ready " + std::to_string(episodes_done));
  // The evaluation's own announcement, answered to the header instead.
  return answer(pipe, "evaluate");
}

PipeStep pipe_step(PlantPipe& pipe, nasdqn::Trainer& t, const nasdqn::TrainerSink* sink, nasdqn::StepEvents* events) {
  *events = nasdqn::StepEvents{};
  const std::uint32_t n = pipe.plant.observation_size;
  const std::uint32_t actions = pipe.plant.action_count;
  float q[nasdqn::kMaxActionCount];
  const auto act = [&](const std::vector<float>& observation) {
    std::uint32_t action = 0;
    const nasdqn::Status s = nasdqn::trainer_act(t, observation.data(), n, &action);
    if (!s.ok()) {
      pipe.error = std::string("the trainer refused the observation: ") + s.message;
      return false;
    }
    if (pipe.with_q) nasdqn::trainer_q_values(t, observation.data(), q);
    return answer(pipe, action_line(action, pipe.with_q ? q : nullptr, actions));
  };
  bool ended = false;
  if (!pipe.in_episode) {
    if (!settle(pipe, "end")) return PipeStep::kFailed;
    std::vector<float> observation;
    if (!read_reset(pipe, n, &observation, &ended)) return ended ? PipeStep::kEndOfInput : PipeStep::kBadInput;
    if (!act(observation)) return PipeStep::kFailed;
    pipe.in_episode = true;
  }
  StepLine step;
  if (!read_step(pipe, n, &step, &ended)) return ended ? PipeStep::kEndOfInput : PipeStep::kBadInput;
  const nasdqn::Status s = nasdqn::trainer_tell(t, step.reward, step.observation.data(), n, step.terminated,
                                                step.truncated, sink, events);
  if (!s.ok()) {
    pipe.error = std::string("the trainer refused the step: ") + s.message;
    return PipeStep::kFailed;
  }
  if (events->episode_ended || events->diverged) {
    pipe.in_episode = false;
    pipe.owes_answer = true;
    return PipeStep::kStepped;
  }
  if (t.episode_step >= pipe.plant.horizon) {
    bad(pipe, "the episode went past the declared horizon=" + std::to_string(pipe.plant.horizon) +
                  " without ending (send terminated or truncated)");
    return PipeStep::kBadInput;
  }
  return act(step.observation) ? PipeStep::kStepped : PipeStep::kFailed;
}

bool pipe_evaluate(PlantPipe& pipe, nasdqn::Policy& policy, std::uint32_t episodes, nasdqn::ReturnStats* out) {
  const std::uint32_t n = policy.net.arch.inputs;
  const std::uint32_t actions = policy.net.arch.outputs;
  // Each network's evaluation is announced, so that a plant with a fixed
  // set of evaluation starts can give every network the same ones (the
  // first may have been announced already, in answer to the header).
  const char* word = "evaluate";
  nasdqn::ReturnStats stats;
  float q[nasdqn::kMaxActionCount];
  for (std::uint32_t e = 0; e < episodes; ++e) {
    bool ended = false;
    if (!settle(pipe, word)) return false;
    word = "end";
    std::vector<float> observation;
    if (!read_reset(pipe, n, &observation, &ended)) {
      if (ended) pipe.error = "end of input during the final evaluation (episode " + std::to_string(e + 1) + ")";
      return false;
    }
    float episode_return = 0.0f;
    for (std::uint32_t steps = 0;; ++steps) {
      std::uint32_t action = 0;
      // A refused reading is answered with the safe action, as deployed.
      const nasdqn::Status checked = nasdqn::policy_act_checked(policy, observation.data(), &action, q);
      (void)checked;
      if (!answer(pipe, action_line(action, pipe.with_q ? q : nullptr, actions))) return false;
      StepLine step;
      if (!read_step(pipe, n, &step, &ended)) {
        if (ended) pipe.error = "end of input during the final evaluation (episode " + std::to_string(e + 1) + ")";
        return false;
      }
      episode_return = episode_return + step.reward;
      observation = step.observation;
      if (step.terminated || step.truncated) break;
      if (steps + 1u >= pipe.plant.horizon) {
        return bad(pipe, "an evaluation episode went past the declared horizon=" + std::to_string(pipe.plant.horizon) +
                             " without ending");
      }
    }
    nasdqn::return_stats_add(stats, episode_return);
    pipe.owes_answer = true;
  }
  *out = stats;
  return true;
}

void pipe_finish(PlantPipe& pipe, const char* word) {
  pipe.owes_answer = false;
  nasdqn_host::write_stdout_line(word);
}

}  // namespace nasdqn_app
