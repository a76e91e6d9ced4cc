// `nasdqn bench`: single-thread training throughput for the 9 ReLU shapes,
// and the race agent's shared-minibatch step against separate updates.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_act.h"
#include "bench/bench_race.h"
#include "bench/bench_shapes.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "host/host.h"
#include "run/owned_trainer.h"
#include "common/param_table.h"
#include "bench/peak_flops.h"
#include "common/text_parse.h"

namespace nasdqn_app {
namespace {

struct BenchRow {
  nasdqn::ArchConfig arch;
  std::size_t weights = 0;
  double steps_per_s = 0;
  double gflop_per_s = 0;
  double peak_rss_mb = 0;
};

// Steps a fixed-architecture trainer for `seconds` after a warm-up that
// fills the replay ring past learning_starts, so every timed step runs one
// minibatch update.
BenchRow bench_shape(const nasdqn::ArchConfig& arch, double seconds) {
  nasdqn::TrainerConfig c;
  c.agent = nasdqn::AgentKind::kFixed;
  c.fixed_arch = arch;
  c.total_episodes = 1000000;
  c.dqn.learning_starts = c.dqn.batch_size;
  BenchRow row;
  row.arch = arch;
  row.weights = nasdqn::param_count(arch);
  OwnedTrainer owned;
  std::string error;
  if (!make_trainer(c, &owned, &error)) return row;
  nasdqn::Trainer* t = owned.trainer.get();
  for (int k = 0; k < 200; ++k) nasdqn::trainer_step(*t, nullptr);
  const double start = nasdqn_host::monotonic_seconds();
  std::uint64_t steps = 0;
  double now = start;
  do {
    for (int k = 0; k < 50; ++k) nasdqn::trainer_step(*t, nullptr);
    steps += 50;
    now = nasdqn_host::monotonic_seconds();
  } while (now - start < seconds);
  row.steps_per_s = static_cast<double>(steps) / (now - start);
  // 10 x batch x weights per step: three batched forwards and one backward.
  row.gflop_per_s = row.steps_per_s * 10.0 * c.dqn.batch_size * static_cast<double>(row.weights) / 1e9;
  row.peak_rss_mb = nasdqn_host::peak_rss_mib();
  return row;
}

std::string shape_list(const RaceBenchRow& r) {
  std::string s;
  for (const nasdqn::ArchConfig& a : r.shapes) {
    char name[32];
    nasdqn::arch_name(a, name, sizeof name);
    s += (s.empty() ? "" : ";") + std::string(name);
  }
  return s;
}

// One JSON object (a member of the list, no trailing comma) or a table.
void print_race_row(const RaceBenchRow& r, bool json) {
  if (json) {
    std::printf("  {\"row\": \"race\", \"networks\": \"%s\", \"batch\": %u, \"shared_us_per_step\": %.2f, "
                "\"separate_us_per_step\": %.2f, \"ratio\": %.4f, \"pairs\": %zu, \"steps_per_s\": %.1f}\n",
                shape_list(r).c_str(), r.batch, r.shared_us, r.separate_us, r.ratio, r.pairs, 1e6 / r.shared_us);
    return;
  }
  std::printf("Race step: %zu networks (%s) on one minibatch of %u, against their separate updates\n"
              "(medians over %zu pairs of alternating steps)\n\n"
              "| one gather + %zu learns, us/step | %zu dqn_update, us/step | ratio (target <= 1.1) | race steps/s |\n"
              "|---:|---:|---:|---:|\n| %.1f | %.1f | %.3f | %.0f |\n",
              r.shapes.size(), shape_list(r).c_str(), r.batch, r.pairs, r.shapes.size(), r.shapes.size(), r.shared_us,
              r.separate_us, r.ratio, 1e6 / r.shared_us);
}

}  // namespace

int cmd_bench(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  double seconds = 2.0;
  bool json = false;
  bool act = false;
  bool race_only = false;
  std::string only;  // "LxU": one shape instead of all nine
  nasdqn::Activation activation = nasdqn::Activation::kRelu;

  while (!args.done()) {
    std::string v;
    bool missing = false;
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(
          "usage: nasdqn bench [--seconds S] [--shape LxU] [--activation A] [--json] [--act] [--race]\n"
          "\n"
          "Single-thread training throughput for each of the 9 network shapes\n"
          "(L in {2,3,4} x U in {32,64,128}), batch 64, one update per environment step:\n"
          "steps/s, weight GFLOP/s (10 x batch x weights per step), its share of the core's\n"
          "measured peak (separate multiplies and adds at the build's vector width), peak RSS;\n"
          "then the race row: the step of K + 1 = 4 networks (2x32, 3x64, 4x128, 2x128) trained\n"
          "on one minibatch (one gather, 4 learns, as the race agent does) against the sum of\n"
          "their 4 separate dqn_update calls, as a ratio (target <= 1.1).\n"
          "  --seconds S      timed seconds per shape (default 2)\n"
          "  --shape LxU      only this shape (e.g. 4x128), for profiling one network\n"
          "  --activation A   relu (default), tanh or leaky_relu\n"
          "  --json           a JSON list instead of the markdown table\n"
          "  --act            instead: nanoseconds per nasdqn::policy_act call (one greedy\n"
          "                   action, batch-1 forward pass) for the same shapes\n"
          "  --race           only the race row\n",
          stdout);
      return kExitOk;
    }
    if (args.option("--seconds", &v, &missing)) {
      float s = 0;
      if (missing || !parse_f32(v, &s) || !(s > 0.0f) || s > 3600.0f) {
        return usage_error("bench", "--seconds takes a number of seconds in (0, 3600], got '" + v + "'");
      }
      seconds = static_cast<double>(s);
    } else if (args.option("--shape", &v, &missing)) {
      only = v;
      if (missing || bench_shapes(activation, only).empty()) {
        return usage_error("bench", "--shape takes LxU with L in {2,3,4} and U in {32,64,128}, got '" + v + "'");
      }
    } else if (args.option("--activation", &v, &missing)) {
      if (missing || !parse_activation(v, &activation)) {
        return usage_error("bench", "--activation takes relu, tanh or leaky_relu, got '" + v + "'");
      }
    } else if (args.flag("--json")) {
      json = true;
    } else if (args.flag("--act")) {
      act = true;
    } else if (args.flag("--race")) {
      race_only = true;
    } else {
      return usage_error("bench", "unknown option '" + args.peek() + "'");
    }
  }
  const std::vector<nasdqn::ArchConfig> shapes = bench_shapes(activation, only);
  if (act) {
    bench_act(seconds, json, shapes);
    return kExitOk;
  }
  if (race_only) {
    print_race_row(bench_race(activation, seconds), json);
    return kExitOk;
  }
  const PeakResult peak = measure_peak_flops(seconds < 1.0 ? 1.0 : seconds);
  std::vector<BenchRow> rows;
  for (const nasdqn::ArchConfig& arch : shapes) rows.push_back(bench_shape(arch, seconds));
  // Profiling one shape (--shape) leaves the race row out.
  const bool with_race = only.empty();
  RaceBenchRow race;
  if (with_race) race = bench_race(activation, seconds);
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const BenchRow& r = rows[k];
      std::printf("  {\"layers\": %u, \"units\": %u, \"activation\": \"%s\", \"weights\": %zu, \"steps_per_s\": %.1f, \"gflop_per_s\": %.3f, "
                  "\"peak_gflop_per_s\": %.3f, \"peak_pct\": %.1f, \"peak_rss_mb\": %.1f}%s\n",
                  r.arch.layers, r.arch.units, nasdqn::activation_name(r.arch.activation), r.weights, r.steps_per_s,
                  r.gflop_per_s, peak.gflop_per_s,
                  100.0 * r.gflop_per_s / peak.gflop_per_s, r.peak_rss_mb, k + 1 < rows.size() || with_race ? "," : "");
    }
    if (with_race) print_race_row(race, true);
    std::printf("]\n");
  } else {
    std::printf("Measured peak: %.1f GFLOP/s (separate mul + add, %zu floats per vector, one thread)\n"
                "Activation: %s\n\n",
                peak.gflop_per_s, peak.lanes, nasdqn::activation_name(activation));
    std::printf("| shape | weights | steps/s | weight GFLOP/s | %% of peak | peak RSS MiB |\n"
                "|---|---:|---:|---:|---:|---:|\n");
    for (const BenchRow& r : rows) {
      std::printf("| %ux%u | %zu | %.0f | %.2f | %.1f | %.1f |\n", r.arch.layers, r.arch.units, r.weights,
                  r.steps_per_s, r.gflop_per_s, 100.0 * r.gflop_per_s / peak.gflop_per_s, r.peak_rss_mb);
    }
    if (with_race) {
      std::printf("\n");
      print_race_row(race, false);
    }
  }
  return kExitOk;
}

}  // namespace nasdqn_app
