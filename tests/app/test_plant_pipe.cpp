// `nasdqn train --plant stdio`: CartPole stepped in another process and
// spoken to over the pipe trains to the built-in cartpole's bits, bad
// lines are refused with one line and exit 2 leaving the checkpoint
// usable, and a pipe that ends resumes to the same files.
#include <doctest/doctest.h>

#include <string>

#include "cli_harness.h"

using namespace nasdqn_app_test;

namespace {

// Small runs of the cartpole scenario's learner (apps/src/run/scenarios.cpp):
// 40-step episodes, learning from step 30.
const std::string kTiny = "--episodes 12 --interval 4 --set dqn.learning_starts=30 --set dqn.batch_size=8 "
                          "--set dqn.replay_capacity=200 --checkpoint-every 4 --set dqn.learning_rate=0.01 "
                          "--set dqn.huber_delta=10 --set dqn.grad_clip=10 --set dqn.bootstrap_on_time_limit=true";

struct PipeOutcome {
  int trainer = -1;  // nasdqn's exit status
  int plant = -1;    // the plant's
  std::string err;   // nasdqn's standard error
  std::string plant_err;
};

// The plant and `nasdqn <args>` connected both ways (a FIFO for the
// trainer's answers), in `dir`.
PipeOutcome run_piped(const std::string& plant_args, const std::string& args, const std::string& dir) {
  const std::string cmd = "cd '" + dir + "' && rm -f answers && mkfifo answers && ( '" + std::string(NASDQN_PIPE_PLANT) +
                          "' " + plant_args + " <answers 2>plant.err; echo $? >plant.rc ) | ( '" +
                          std::string(NASDQN_APP_BINARY) + "' " + args + " >answers 2>trainer.err; echo $? >trainer.rc )";
  REQUIRE(std::system(cmd.c_str()) == 0);
  PipeOutcome o;
  o.trainer = std::stoi(slurp(dir + "/trainer.rc"));
  o.plant = std::stoi(slurp(dir + "/plant.rc"));
  o.err = slurp(dir + "/trainer.err");
  o.plant_err = slurp(dir + "/plant.err");
  return o;
}

std::string without_last_column(const std::string& csv) {
  std::string out, line;
  for (const char c : csv) {
    if (c != '\n') {
      line.push_back(c);
      continue;
    }
    out += line.substr(0, line.rfind(',')) + "\n";
    line.clear();
  }
  return out;
}

// A policy file's parameters (its header names the plant, whose kind and
// box are the plant's own, and its CRC covers the header).
std::string policy_parameters(const std::string& blob) {
  REQUIRE(blob.size() > 24u + 32u + 4u);
  return blob.substr(24 + 32, blob.size() - 24 - 32 - 4);
}

// A number of run.json by its key.
std::string json_value(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  const std::size_t begin = at + key.size() + 4;
  return json.substr(begin, json.find_first_of(",}", begin) - begin);
}

std::string builtin(const std::string& agent, const std::string& dir) {
  const std::string out = "builtin-" + agent;
  const Outcome o = run_cli("train --agent " + agent + " --seed 3 " + kTiny +
                                " --set plant=cartpole --set cartpole.horizon=40 --out " + out,
                            dir);
  REQUIRE(o.exit_code == 0);
  return dir + "/" + out;
}

std::string piped_args(const std::string& agent, const std::string& out) {
  return "train --plant stdio --agent " + agent + " --seed 3 " + kTiny + " --out " + out;
}

void check_same_run(const std::string& a, const std::string& b, const std::string& stem) {
  CAPTURE(stem);
  CHECK(without_last_column(slurp(a + "/runs/" + stem + ".csv")) == without_last_column(slurp(b + "/runs/" + stem + ".csv")));
  CHECK(slurp(a + "/runs/" + stem + "-decisions.csv") == slurp(b + "/runs/" + stem + "-decisions.csv"));
  CHECK(policy_parameters(slurp(a + "/policies/" + stem + ".policy")) ==
        policy_parameters(slurp(b + "/policies/" + stem + ".policy")));
  const std::string ja = slurp(a + "/runs/" + stem + "-run.json"), jb = slurp(b + "/runs/" + stem + "-run.json");
  for (const char* key : {"total_steps", "total_updates", "switches", "greedy_mean", "greedy_std", "deployed_arch"}) {
    CAPTURE(key);
    CHECK(json_value(ja, key) == json_value(jb, key));
  }
}

}  // namespace

TEST_CASE("a CartPole over the pipe trains to the built-in cartpole's bits, its greedy evaluation included") {
  const std::string dir = scratch_dir("plant_pipe_same");
  for (const char* agent : {"nas", "medium"}) {
    CAPTURE(agent);
    const std::string a = builtin(agent, dir);
    const PipeOutcome p = run_piped("--seed 3 --horizon 40", piped_args(agent, std::string("piped-") + agent), dir);
    INFO(p.err);
    INFO(p.plant_err);
    REQUIRE(p.trainer == 0);
    CHECK(p.plant == 0);
    check_same_run(a, dir + "/piped-" + agent, std::string(agent) + "-seed3");
  }
  // nas's update after the final episode switched: its post-update
  // network is evaluated over the pipe too, after its own 'evaluate'.
  const std::string ja = slurp(dir + "/builtin-nas/runs/nas-seed3-run.json");
  REQUIRE(json_value(ja, "final_switch") == "true");
  CHECK(json_value(ja, "greedy_mean_post_update") ==
        json_value(slurp(dir + "/piped-nas/runs/nas-seed3-run.json"), "greedy_mean_post_update"));
  // Its policy runs through act; evaluate, which simulates, refuses it.
  const Outcome evaluated = run_cli("evaluate --policy piped-nas/policies/nas-seed3.policy", dir);
  CHECK(evaluated.exit_code == 2);
  CHECK(evaluated.err.find("nasdqn act") != std::string::npos);
  // The configuration names the plant's description.
  const std::string config = slurp(dir + "/piped-nas/config.json");
  CHECK(config.find("\"plant\": \"external\"") != std::string::npos);
  CHECK(config.find("\"external.observations\": 4") != std::string::npos);
  CHECK(config.find("\"external.horizon\": 40") != std::string::npos);
}

TEST_CASE("an ended pipe is a clean stop; --resume with the plant again gives the same files") {
  const std::string dir = scratch_dir("plant_pipe_resume");
  const PipeOutcome straight = run_piped("--seed 3 --horizon 40", piped_args("nas", "straight"), dir);
  REQUIRE(straight.trainer == 0);
  // The plant leaves after episode 6 (two episodes past a checkpoint).
  const PipeOutcome cut = run_piped("--seed 3 --horizon 40 --stop-after 6", piped_args("nas", "cut"), dir);
  CHECK(cut.trainer == 0);
  CHECK(cut.plant == 0);
  CHECK(cut.err.find("end of input after episode 6") != std::string::npos);
  CHECK(cut.err.find("--resume") != std::string::npos);
  CHECK(line_count(slurp(dir + "/cut/runs/nas-seed3.csv")) == 7);
  const PipeOutcome resumed = run_piped("--seed 3 --horizon 40", piped_args("nas", "cut") + " --resume", dir);
  INFO(resumed.err);
  REQUIRE(resumed.trainer == 0);
  check_same_run(dir + "/straight", dir + "/cut", "nas-seed3");
  // A pipe that ends in the final evaluation (after the answer to episode
  // 12, "evaluate"): the training stays checkpointed, and a resume answers
  // the header with "evaluate" and evaluates again, to the same numbers.
  const PipeOutcome in_eval = run_piped("--seed 3 --horizon 40 --stop-after 12", piped_args("nas", "eval-cut"), dir);
  CHECK(in_eval.trainer == 0);
  CHECK(in_eval.err.find("end of input during the final evaluation") != std::string::npos);
  CHECK(line_count(in_eval.err) == 1);
  const PipeOutcome evaluated = run_piped("--seed 3 --horizon 40", piped_args("nas", "eval-cut") + " --resume", dir);
  INFO(evaluated.err);
  REQUIRE(evaluated.trainer == 0);
  CHECK(evaluated.plant == 0);
  check_same_run(dir + "/straight", dir + "/eval-cut", "nas-seed3");
  // A finished run: the plant is told so at once.
  const PipeOutcome again = run_piped("--seed 3 --horizon 40", piped_args("nas", "cut") + " --resume", dir);
  CHECK(again.trainer == 0);
  CHECK(again.plant == 0);
}

TEST_CASE("a bad line is one line on stderr and exit 2; the last checkpoint resumes to the straight run") {
  const std::string dir = scratch_dir("plant_pipe_bad");
  const PipeOutcome straight = run_piped("--seed 3 --horizon 40", piped_args("medium", "straight"), dir);
  REQUIRE(straight.trainer == 0);
  const struct {
    const char* kind;
    const char* words;
  } cases[] = {
      {"nan", "NaN or Inf"},
      {"count", "3 observation values, the plant declared 4"},
      {"word", "unknown word 'stepp'"},
      {"step-first", "a step before a reset"},
      {"reset-mid", "a reset in the middle of an episode"},
      {"reward", "outside the declared reward_min=1"},
      {"flag", "must each be 0 or 1"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.kind);
    const std::string out = std::string("bad-") + c.kind;
    // A checkpoint first: the run resumes from episode 4 and breaks in
    // the second episode it runs.
    REQUIRE(run_piped("--seed 3 --horizon 40 --stop-after 4", piped_args("medium", out), dir).trainer == 0);
    const PipeOutcome broken =
        run_piped("--seed 3 --horizon 40 --bad " + std::string(c.kind), piped_args("medium", out) + " --resume", dir);
    CHECK(broken.trainer == 2);
    CHECK(broken.plant == 0);  // told to stop
    CHECK(line_count(broken.err) == 1);
    CHECK(broken.err.find(c.words) != std::string::npos);
    CHECK(broken.err.find("plant line") != std::string::npos);
    const PipeOutcome resumed = run_piped("--seed 3 --horizon 40", piped_args("medium", out) + " --resume", dir);
    REQUIRE(resumed.trainer == 0);
    check_same_run(dir + "/straight", dir + "/" + out, "medium-seed3");
  }
}

TEST_CASE("the plant's header is validated like any configuration, and the agents that need a simulator refuse it") {
  const std::string dir = scratch_dir("plant_pipe_header");
  const auto header_run = [&](const std::string& header, const std::string& args) {
    std::ofstream(dir + "/header.txt") << header << "\n";
    return run_cli(args, dir, "", dir + "/header.txt");
  };
  const std::string good = "plant observations=2 actions=3 low=-1,-2 high=1,2 reward_min=-1 reward_max=0 horizon=100";
  const std::string medium = "train --plant stdio --agent medium --seed 1 --episodes 3 --out h";
  struct {
    std::string header;
    const char* words;
  } cases[] = {
      {"", "first line must be the plant's header"},
      {"reset 0 0", "first line must be the plant's header"},
      {"plant observations=2 actions=3 low=-1,-2 high=1,2 reward_min=-1 reward_max=0", "lacks horizon="},
      {good + " colour=red", "header item 'colour=red'"},
      {good + " horizon=5", "names horizon twice"},
      {"plant observations=9 actions=3 low=-1,-2 high=1,2 reward_min=-1 reward_max=0 horizon=100", "low has 2 values, observations=9"},
      {"plant observations=2 actions=3 low=-1,-2 high=1,-3 reward_min=-1 reward_max=0 horizon=100", "external.low and external.high"},
      {"plant observations=2 actions=3 low=-1,x high=1,2 reward_min=-1 reward_max=0 horizon=100", "external.low"},
      {"plant observations=2 actions=3 low=-inf,-2 high=inf,2 reward_min=-1 reward_max=0 horizon=100", "finite width"},
      {"plant observations=3 actions=3 low=-1,-2,-3 high=1,2,3 probe_low=-1,-1 probe_high=1,1,1 reward_min=-1 "
       "reward_max=0 horizon=100",
       "probe_low has 2 values, observations=3"},
      {"plant observations=2 actions=3 low=-1,-2,0 high=1,2 reward_min=-1 reward_max=0 horizon=100",
       "low has 3 values, observations=2"},
      {good + " safe_action=3", "external.safe_action"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.header);
    const Outcome o = header_run(c.header, medium);
    CHECK(o.exit_code == 2);
    CHECK(line_count(o.err) == 1);
    CHECK(o.err.find(c.words) != std::string::npos);
    CHECK(o.out == "stop\n");  // the header is answered
  }
  for (const char* agent : {"grow", "race"}) {
    CAPTURE(agent);
    const Outcome o = header_run(good, "train --plant stdio --agent " + std::string(agent) + " --seed 1 --out h2");
    CHECK(o.exit_code == 2);
    CHECK(o.err.find("an external plant has none") != std::string::npos);
  }
  // A header alone, then the end of input: ready 0, a clean stop.
  const Outcome ended = header_run(good, medium);
  CHECK(ended.exit_code == 0);
  CHECK(ended.out == "ready 0\n");
  CHECK(run_cli("train --agent medium --seed 1 --q --out h3", dir).exit_code == 2);
  // An external plant without the pipe would have nothing to step it.
  const Outcome unpiped = run_cli("train --agent medium --seed 1 --set plant=external --out h4", dir);
  CHECK(unpiped.exit_code == 2);
  CHECK(unpiped.err.find("train it with nasdqn train --plant stdio") != std::string::npos);
}

TEST_CASE("--q: every action line carries the Q-values") {
  const std::string dir = scratch_dir("plant_pipe_q");
  const PipeOutcome p = run_piped("--seed 3 --horizon 40 --q", piped_args("small", "q") + " --q", dir);
  INFO(p.plant_err);
  CHECK(p.trainer == 0);
  CHECK(p.plant == 0);
}

TEST_CASE("tools/gym-plant trains over the pipe and runs the exported policy with nasdqn act") {
  // Gymnasium's API and CartPole-v1 from a stand-in package
  // (tests/app/data/gymnasium_stand_in), so no package is installed.
  const std::string dir = scratch_dir("plant_pipe_gym");
  const std::string cmd = "cd '" + dir + "' && PYTHONPATH='" + std::string(NASDQN_APP_TEST_DATA) +
                          "/gymnasium_stand_in' python3 '" + std::string(NASDQN_SOURCE_DIR) +
                          "/tools/gym-plant' CartPole-v1 --nasdqn '" + std::string(NASDQN_APP_BINARY) +
                          "' --out g --agent nas --episodes 12 --eval-episodes 3 -- --set dqn.learning_starts=50 "
                          ">out.txt 2>err.txt";
  const int status = std::system(cmd.c_str());
  INFO(slurp(dir + "/err.txt"));
  REQUIRE(status == 0);
  const std::string out = slurp(dir + "/out.txt");
  CHECK(out.find("CartPole-v1: nas seed 1, greedy mean return") != std::string::npos);
  CHECK(out.find("over 3 episodes (nasdqn act)") != std::string::npos);
  const std::string config = slurp(dir + "/g/config.json");
  CHECK(config.find("\"external.solved_return\": 475") != std::string::npos);
  CHECK(config.find("\"external.horizon\": 500") != std::string::npos);
  CHECK(slurp(dir + "/g/runs/nas-seed1-run.json").find("\"finished\": true") != std::string::npos);
}
