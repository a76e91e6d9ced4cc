// A run's final policy, end to end: the run writes DIR/policies/*.policy
// and greedy_mean; `nasdqn export` writes the blob and a C++ header;
// the header, compiled here with this build's compiler and flags and linked
// with this build's libnasdqn.a, reproduces the blob bit for bit and acts
// like it; `nasdqn evaluate` and the controller example agree; bad input
// exits 2 with one line on stderr.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "report/json_mini.h"
#include "nasdqn/policy.h"
#include "run/policy_file.h"

using namespace nasdqn_app_test;
namespace fs = std::filesystem;

namespace {

// A tiny but complete experiment (as in test_cli.cpp): 30-step episodes.
const char* const kTiny =
    "--episodes 6 --interval 2 --set env.horizon=30 --set dqn.learning_starts=40 "
    "--set dqn.batch_size=8 --set dqn.replay_capacity=200";

std::string line_value(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key + ": ");
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size() + 2;
  return text.substr(from, text.find('\n', from) - from);
}

std::string json_text(const std::string& path, const std::string& member) {
  nasdqn_app::JsonValue v;
  std::string error;
  REQUIRE(nasdqn_app::parse_json(slurp(path), &v, &error));
  const nasdqn_app::JsonValue* m = nasdqn_app::json_member(v, member);
  REQUIRE(m != nullptr);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(m->number)));
  return buf;
}

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

std::vector<float> observations() {
  std::vector<float> obs;
  nasdqn::Rng rng = nasdqn::rng_from_seed(17);
  for (int k = 0; k < 32; ++k) {
    nasdqn::PendulumState s;
    s.theta = nasdqn::rng_uniform(rng, -3.0f, 3.0f);
    s.omega = nasdqn::rng_uniform(rng, -8.0f, 8.0f);
    float o[3];
    nasdqn::pendulum_observe(s, o);
    obs.insert(obs.end(), o, o + 3);
  }
  return obs;
}

// "NAME action q0 q1 q2" per observation, Q as float bits.
std::string act_lines(const char* name, nasdqn::Policy& p, const std::vector<float>& obs) {
  std::string out;
  for (std::size_t i = 0; i < obs.size(); i += 3) {
    float q[3];
    const std::uint32_t a = nasdqn::policy_q_values(p, &obs[i], q);
    char line[96];
    std::snprintf(line, sizeof line, "%s %u %08x %08x %08x\n", name, a, bits(q[0]), bits(q[1]), bits(q[2]));
    out += line;
  }
  return out;
}

// A program that includes both generated headers, builds each Policy from
// flash with make_policy, writes its blob and prints its actions.
std::string driver_source(const std::vector<float>& obs) {
  std::string s =
      "#include <cstdio>\n#include <cstring>\n#include \"nas.h\"\n#include \"small.h\"\n"
      "static const float kObs[] = {";
  for (float v : obs) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%af,", static_cast<double>(v));
    s += buf;
  }
  s += "};\n"
       "static std::uint32_t bits(float x) { std::uint32_t b; std::memcpy(&b, &x, sizeof b); return b; }\n"
       "template <std::size_t N>\n"
       "static int drive(const char* name, nasdqn::Status (*make)(nasdqn::Policy*, float (&)[N]), const char* file) {\n"
       "  static float scratch[N];\n"
       "  nasdqn::Policy p;\n"
       "  if (!make(&p, scratch).ok()) return 1;\n"
       "  static unsigned char blob[1 << 20];\n"
       "  std::size_t n = 0;\n"
       "  if (!nasdqn::policy_blob_save(p.net, blob, sizeof blob, &n).ok()) return 1;\n"
       "  std::FILE* f = std::fopen(file, \"wb\");\n"
       "  if (f == nullptr || std::fwrite(blob, 1, n, f) != n || std::fclose(f) != 0) return 1;\n"
       "  for (std::size_t i = 0; i < sizeof kObs / sizeof kObs[0]; i += 3) {\n"
       "    float q[3];\n"
       "    const std::uint32_t a = nasdqn::policy_q_values(p, &kObs[i], q);\n"
       "    std::printf(\"%s %u %08x %08x %08x\\n\", name, static_cast<unsigned>(a), static_cast<unsigned>(bits(q[0])),\n"
       "                static_cast<unsigned>(bits(q[1])), static_cast<unsigned>(bits(q[2])));\n"
       "  }\n"
       "  return 0;\n"
       "}\n"
       "int main() {\n"
       "  return drive(\"nas\", policy_nas_seed1::make_policy, \"nas_from_header.policy\") +\n"
       "         drive(\"small\", small_policy::make_policy, \"small_from_header.policy\");\n"
       "}\n";
  return s;
}

}  // namespace

TEST_CASE("a finished run exports its policy as a blob and as a header that compiles and acts the same") {
  const std::string dir = scratch_dir("export");
  REQUIRE(run_cli(std::string("run --agents nas,small --seeds 1 ") + kTiny + " --jobs 2 --out x", dir).exit_code == 0);
  for (const char* stem : {"nas-seed1", "small-seed1"}) {
    CAPTURE(stem);
    const std::string policy = dir + "/x/policies/" + stem + ".policy";
    REQUIRE(fs::exists(policy));
    // run.json's greedy evaluation is what `nasdqn evaluate` prints for the
    // run's own pendulum (30-step episodes), 100 episodes, seed 1.
    const std::string json = dir + "/x/runs/" + stem + "-run.json";
    const Outcome ev = run_cli("evaluate --policy x/policies/" + std::string(stem) + ".policy --set env.horizon=30", dir);
    REQUIRE(ev.exit_code == 0);
    CHECK(ev.err.empty());
    CHECK(line_value(ev.out, "mean_return") == json_text(json, "greedy_mean"));
    CHECK(line_value(ev.out, "std_return") == json_text(json, "greedy_std"));
    CHECK(ev.out.find("episodes: 100 greedy, seed 1, horizon 30") != std::string::npos);
    // The report carries it in summary.csv's greedy_mean column (the ninth;
    // later columns are appended after it).
    const std::string csv = slurp(dir + "/x/summary.csv");
    CHECK(csv.rfind("agent,seed,final_mean,final_std,peak,episodes_to_threshold,train_seconds,switch_seconds,"
                    "greedy_mean,", 0) == 0);
    const std::string agent = std::string(stem).substr(0, std::string(stem).find('-'));
    const std::size_t row = csv.find("\n" + agent + ",1,");
    REQUIRE(row != std::string::npos);
    std::string line = csv.substr(row + 1, csv.find('\n', row + 1) - row - 1);
    for (int column = 0; column < 8; ++column) line.erase(0, line.find(',') + 1);
    CHECK(line.substr(0, line.find(',')) == line_value(ev.out, "mean_return"));
  }

  // Both formats.
  REQUIRE(run_cli("export --run x/runs/nas-seed1 --format blob --out nas.policy", dir).exit_code == 0);
  CHECK(slurp(dir + "/nas.policy") == slurp(dir + "/x/policies/nas-seed1.policy"));
  REQUIRE(run_cli("export --run x/runs/nas-seed1/ --format header --out nas.h", dir).exit_code == 0);
  REQUIRE(run_cli("export --run x/runs/small-seed1 --format header --namespace small_policy --out small.h", dir)
              .exit_code == 0);
  const std::string header = slurp(dir + "/nas.h");
  CHECK(header.find("namespace policy_nas_seed1 {") != std::string::npos);
  CHECK(header.find("inline constexpr float kParams[kParamCount]") != std::string::npos);
  CHECK(header.find("make_policy(") != std::string::npos);

  // Compile both headers into one program with this build's compiler and
  // flags (and the project's warnings as errors), link libnasdqn.a, run it.
  const std::vector<float> obs = observations();
  std::ofstream(dir + "/driver.cpp") << driver_source(obs);
  const std::string compile = std::string("cd '") + dir + "' && " + NASDQN_CXX + " " + NASDQN_CXX_FLAGS +
                              " -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror"
                              " -I'" NASDQN_INCLUDE_DIR "' -I. driver.cpp '" NASDQN_LIBRARY "' " NASDQN_LD_FLAGS
                              " -o driver > compile.log 2>&1";
  const int rc = std::system(compile.c_str());
  INFO(slurp(dir + "/compile.log"));
  REQUIRE(rc == 0);
  const std::string printed_file = dir + "/driver.out";
  REQUIRE(std::system(("cd '" + dir + "' && ./driver > driver.out").c_str()) == 0);

  // Every float of the header is the blob's float (the blob rebuilt from
  // the header's Policy equals the exported one byte for byte, CRC included),
  // and the header's Policy gives the blob Policy's actions and Q bits.
  CHECK(slurp(dir + "/nas_from_header.policy") == slurp(dir + "/x/policies/nas-seed1.policy"));
  CHECK(slurp(dir + "/small_from_header.policy") == slurp(dir + "/x/policies/small-seed1.policy"));
  nasdqn_app::LoadedPolicy nas, small;
  std::string error;
  REQUIRE(nasdqn_app::load_policy_file(dir + "/nas.policy", &nas, &error));
  REQUIRE(nasdqn_app::load_policy_file(dir + "/x/policies/small-seed1.policy", &small, &error));
  CHECK(slurp(printed_file) == act_lines("nas", nas.policy, obs) + act_lines("small", small.policy, obs));
}

TEST_CASE("the controller example prints what nasdqn evaluate --episodes 10 prints") {
  const std::string dir = scratch_dir("controller");
  REQUIRE(run_cli(std::string("train --agent nas --seed 2 ") + kTiny + " --out x", dir).exit_code == 0);
  REQUIRE(run_cli("export --run x/runs/nas-seed2 --format blob --out p.policy", dir).exit_code == 0);
  for (const char* seed : {"1", "7"}) {
    CAPTURE(seed);
    const Outcome ev = run_cli(std::string("evaluate --policy p.policy --episodes 10 --seed ") + seed, dir);
    REQUIRE(ev.exit_code == 0);
    const std::string out = dir + "/example.out";
    REQUIRE(std::system(("'" NASDQN_CONTROLLER_EXAMPLE "' '" + dir + "/p.policy' " + seed + " > '" + out + "'").c_str()) ==
            0);
    const std::string example = slurp(out);
    CHECK(example.find("episode 10: return ") != std::string::npos);
    CHECK_FALSE(line_value(example, "mean_return").empty());
    CHECK(line_value(example, "mean_return") == line_value(ev.out, "mean_return"));
  }
}

TEST_CASE("export and evaluate: bad input is one line on stderr and exit code 2") {
  const std::string dir = scratch_dir("export_bad");
  REQUIRE(run_cli(std::string("train --agent small --seed 1 ") + kTiny + " --out x", dir).exit_code == 0);
  std::string blob = slurp(dir + "/x/policies/small-seed1.policy");
  REQUIRE(blob.size() > 100);
  std::string flipped = blob;
  flipped[60] = static_cast<char>(flipped[60] ^ 0x01);
  std::ofstream(dir + "/flipped.policy", std::ios::binary) << flipped;
  std::ofstream(dir + "/short.policy", std::ios::binary) << blob.substr(0, blob.size() - 1);
  const char* const cases[] = {
      "export",
      "export --run x/runs/small-seed1 --format blob",
      "export --run x/runs/small-seed1 --out o",
      "export --run x/runs/small-seed1 --format json --out o",
      "export --run x/small-seed1 --format blob --out o",
      "export --run x/runs/small --format blob --out o",
      "export --run x/runs/small-seed2 --format blob --out o",
      "export --run x/runs/small-seed1 --format header --namespace 3d --out o",
      "export --run x/runs/small-seed1 --format header --namespace std --out o",
      "export --run x/runs/small-seed1 --format blob --out o --frob",
      "evaluate",
      "evaluate --policy missing.policy",
      "evaluate --policy flipped.policy",
      "evaluate --policy short.policy",
      "evaluate --policy x/runs/small-seed1.csv",
      "evaluate --policy x/policies/small-seed1.policy --episodes 0",
      "evaluate --policy x/policies/small-seed1.policy --episodes many",
      "evaluate --policy x/policies/small-seed1.policy --seed -1",
      "evaluate --policy x/policies/small-seed1.policy --set dqn.gamma=0.5",
      "evaluate --policy x/policies/small-seed1.policy --set env.horizon=0",
      "evaluate --policy x/policies/small-seed1.policy --bogus",
  };
  for (const char* c : cases) {
    CAPTURE(c);
    const Outcome o = run_cli(c, dir);
    CHECK(o.exit_code == 2);
    CHECK(o.out.empty());
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
    CHECK(o.err.rfind(std::string("nasdqn ") + (c[1] == 'x' ? "export" : "evaluate") + ": ", 0) == 0);
  }
  CHECK_FALSE(fs::exists(dir + "/o"));
  const Outcome flip = run_cli("evaluate --policy flipped.policy", dir);
  CHECK(flip.err.find("CRC-32") != std::string::npos);
  for (const char* help : {"export --help", "evaluate --help"}) {
    const Outcome o = run_cli(help, dir);
    CHECK(o.exit_code == 0);
    CHECK(o.out.rfind("usage: nasdqn ", 0) == 0);
  }
  // An unfinished run has no policy to export.
  CHECK(run_cli("export --run x/runs/nas-seed1 --format blob --out o", dir).exit_code == 2);
}
