// A plant on the other end of `nasdqn train --plant stdio`: CartPole-v1 by
// Gymnasium's rules (the library's cartpole, nasdqn/cartpole.h), stepped
// here, in its own process, and spoken to over standard input and output
// as any integrator's program would. Its start states come from the same
// streams the built-in plant draws from (the training run's environment
// stream, then the report's evaluation stream), so that a run over the
// pipe can be compared with the built-in `cartpole` bit for bit.
//
//   cartpole_pipe_plant --seed K [--horizon H] [--stop-after N] [--bad KIND] [--q]
//
// --stop-after N closes the pipe after episode N's end (a clean end of
// input; episodes are counted on from those the trainer said were done, the
// evaluation's included); --bad KIND sends one line that breaks the protocol in episode 2
// (nan, count, word, step-first, reset-mid, reward, flag); --q expects the
// Q-values in every action line. Exit 0 when the trainer said done or
// stop, 3 on anything unexpected.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "nasdqn/plant.h"
#include "nasdqn/policy.h"
#include "nasdqn/rng.h"

namespace {

std::string hex(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", static_cast<double>(v));
  return buf;
}

std::string list(const float* v, int n) {
  std::string s;
  for (int d = 0; d < n; ++d) s += (d ? "," : "") + hex(v[d]);
  return s;
}

std::string values(const float* v, int n) {
  std::string s;
  for (int d = 0; d < n; ++d) s += " " + hex(v[d]);
  return s;
}

int fail(const std::string& why) {
  std::fprintf(stderr, "cartpole_pipe_plant: %s\n", why.c_str());
  return 3;
}

bool send(const std::string& line) {
  std::cout << line << '\n' << std::flush;
  return static_cast<bool>(std::cout);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  std::uint32_t horizon = 500;
  long stop_after = -1;
  std::string bad;
  bool with_q = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--seed" && k + 1 < argc) seed = std::strtoull(argv[++k], nullptr, 10);
    else if (a == "--horizon" && k + 1 < argc) horizon = static_cast<std::uint32_t>(std::strtoul(argv[++k], nullptr, 10));
    else if (a == "--stop-after" && k + 1 < argc) stop_after = std::strtol(argv[++k], nullptr, 10);
    else if (a == "--bad" && k + 1 < argc) bad = argv[++k];
    else if (a == "--q") with_q = true;
    else return fail("unknown argument " + a);
  }
  nasdqn::PlantConfig plant;
  plant.kind = nasdqn::PlantKind::kCartPole;
  plant.cartpole.horizon = horizon;
  const nasdqn::CartPoleConfig& c = plant.cartpole;
  // The built-in plant's description, as a plant would declare itself: the
  // observation box (velocities unbounded) and the box of its synthetic
  // states.
  const float inf = std::numeric_limits<float>::infinity();
  const float low[4] = {-2.0f * c.x_threshold, -inf, -2.0f * c.theta_threshold, -inf};
  const float high[4] = {2.0f * c.x_threshold, inf, 2.0f * c.theta_threshold, inf};
  const float probe_high[4] = {c.x_threshold, c.probe_speed, c.theta_threshold, c.probe_speed};
  const float probe_low[4] = {-probe_high[0], -probe_high[1], -probe_high[2], -probe_high[3]};
  if (!send("plant observations=4 actions=2 low=" + list(low, 4) + " high=" + list(high, 4) +
            " probe_low=" + list(probe_low, 4) + " probe_high=" + list(probe_high, 4) +
            " reward_min=1 reward_max=1 horizon=" + std::to_string(horizon))) {
    return fail("cannot write");
  }
  std::string line;
  if (!std::getline(std::cin, line)) return fail("no answer to the header");
  if (line == "stop" || line == "done") return 0;
  nasdqn::Rng starts = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kEnvironment);
  long done_before = 0;
  if (line == "evaluate") {
    // A run resumed after its training: only the evaluation remains.
    starts = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  } else if (line.rfind("ready ", 0) == 0) {
    done_before = std::strtol(line.c_str() + 6, nullptr, 10);
    for (long e = 0; e < done_before; ++e) (void)nasdqn::plant_reset(plant, starts);  // the episodes already run
  } else {
    return fail("expected ready or evaluate, got " + line);
  }

  for (long episode = done_before + 1;; ++episode) {
    nasdqn::PlantState state = nasdqn::plant_reset(plant, starts);
    float observation[nasdqn::kMaxObservationSize];
    nasdqn::plant_observe(plant, state, observation);
    if (bad == "step-first" && episode == done_before + 2) {
      send("step 1 0 0" + values(observation, 4));
    } else {
      send("reset" + values(observation, 4));
    }
    for (int t = 0;; ++t) {
      if (!std::getline(std::cin, line)) return fail("the trainer went away");
      if (line == "stop") return 0;
      if (line.rfind("action ", 0) != 0) return fail("expected an action, got " + line);
      std::istringstream words(line.substr(7));
      unsigned action = 9;
      words >> action;
      if (action > 1u) return fail("action out of range: " + line);
      if (with_q) {
        std::string q;
        float q0 = 0, q1 = 0;
        words >> q >> q0 >> q1;
        if (q != "q" || !words) return fail("expected Q-values in " + line);
      }
      const nasdqn::PlantStep step = nasdqn::plant_step(plant, &state, action);
      std::string out = "step 1 " + std::string(step.terminated ? "1" : "0") + " " + (step.truncated ? "1" : "0") +
                        values(step.observation, 4);
      if (episode == done_before + 2 && t == 3) {
        float broken[4];
        std::memcpy(broken, step.observation, sizeof broken);
        if (bad == "nan") out = "step 1 0 0 nan" + values(broken + 1, 3);
        if (bad == "count") out = "step 1 0 0" + values(broken, 3);
        if (bad == "word") out = "stepp 1 0 0" + values(broken, 4);
        if (bad == "reset-mid") out = "reset" + values(broken, 4);
        if (bad == "reward") out = "step 2 0 0" + values(broken, 4);
        if (bad == "flag") out = "step 1 2 0" + values(broken, 4);
      }
      send(out);
      if (!step.terminated && !step.truncated) continue;
      if (!std::getline(std::cin, line)) return fail("no answer to an episode's end");
      if (line == "done" || line == "stop") return 0;
      if (line == "evaluate") {
        // The greedy evaluation: the report's evaluation stream.
        starts = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
      } else if (line != "end") {
        return fail("expected end, evaluate or done, got " + line);
      }
      if (stop_after >= 0 && episode >= stop_after) return 0;  // close the pipe: end of input
      break;
    }
  }
}
