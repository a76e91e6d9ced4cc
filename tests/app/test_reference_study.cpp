// The committed references are what this code makes of their committed
// summaries, byte for byte:
// - the reference study (apps/reference-run/study) and the classic-control
//   study (apps/reference-run/classic-study): `nasdqn report --study` on a
//   copy rewrites study.md, study.csv, study.html, the performance profiles
//   and the cost planes;
// - the reference run (apps/reference-run): `nasdqn report` on a copy
//   rewrites its summaries, report and figures from its summary.json.
// A change to the report's output fails here until the reference is
// rebuilt (the commands below), so the tree never holds a report that its
// own code would not write. Label "slow": one DP solve per scenario,
// seconds at -O3, much longer under -O0 and the sanitizers.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "cli_harness.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

TEST_CASE("reference studies: nasdqn report --study rebuilds the committed files byte for byte") {
  for (const char* study : {"study", "classic-study"}) {
    CAPTURE(study);
    INFO("after a change to the study report, rebuild the reference: "
         "build/run/apps/nasdqn report --study apps/reference-run/" << study);
    const fs::path reference = fs::path(NASDQN_SOURCE_DIR) / "apps/reference-run" / study;
    REQUIRE(fs::exists(reference / "study.md"));
    const std::string dir = scratch_dir(std::string("reference_") + study);
    fs::copy(reference, dir + "/study", fs::copy_options::recursive);
    const Outcome o = run_cli("report --study study", dir);
    CAPTURE(o.err);
    REQUIRE(o.exit_code == 0);
    int compared = 0;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(reference)) {
      const std::string name = e.path().filename().string();
      const bool figure = name.rfind("performance_profile_", 0) == 0 || name.rfind("cost_plane_", 0) == 0;
      const bool written = e.path().parent_path() == reference ? name.rfind("study.", 0) == 0
                                                               : figure && e.path().parent_path() == reference / "figures";
      if (!e.is_regular_file() || !written) continue;
      CAPTURE(e.path().string());
      CHECK(slurp(dir + "/study/" + fs::relative(e.path(), reference).string()) == slurp(e.path().string()));
      ++compared;
    }
    CHECK(compared >= 5);  // study.md, study.csv, study.html, one profile and one cost plane at least
  }
}

TEST_CASE("reference run: nasdqn report rebuilds its summaries and report from summary.json byte for byte") {
  // apps/reference-run holds the paper's protocol as tools/run made it,
  // without its run files: summary.json keeps every run's metrics, and
  // `nasdqn report` on the folder writes summary.csv, summary.md,
  // summary.json, report.html and the figures that need no run files from
  // it. The learning curves and the architecture frequency are tools/run's
  // own, left as they are.
  INFO("after a change to the report, rebuild the reference: build/run/apps/nasdqn report apps/reference-run");
  const fs::path reference = fs::path(NASDQN_SOURCE_DIR) / "apps/reference-run";
  REQUIRE(fs::exists(reference / "summary.json"));
  REQUIRE_FALSE(fs::exists(reference / "runs"));
  const std::string dir = scratch_dir("reference_run");
  fs::create_directories(dir + "/ref/figures");
  for (const fs::directory_entry& e : fs::directory_iterator(reference)) {
    if (e.is_regular_file()) fs::copy_file(e.path(), dir + "/ref/" + e.path().filename().string());
  }
  for (const fs::directory_entry& e : fs::directory_iterator(reference / "figures")) {
    fs::copy_file(e.path(), dir + "/ref/figures/" + e.path().filename().string());
  }
  // The files the report writes are taken away first, so that each one
  // compared below was written by this rebuild.
  const char* written[] = {"summary.csv",
                           "summary.md",
                           "summary.json",
                           "report.html",
                           "figures/final_performance.svg",
                           "figures/episodes_to_threshold.svg",
                           "figures/stability.svg",
                           "figures/compute_cost.svg",
                           "figures/switch_dip.svg",
                           "figures/cost_plane.svg"};
  for (const char* name : written) fs::remove(dir + "/ref/" + name);
  fs::copy_file(reference / "summary.json", dir + "/ref/summary.json");
  const Outcome o = run_cli("report ref", dir);
  CAPTURE(o.err);
  REQUIRE(o.exit_code == 0);
  for (const char* name : written) {
    CAPTURE(name);
    REQUIRE(fs::exists(dir + "/ref/" + name));
    CHECK(slurp(dir + "/ref/" + name) == slurp((reference / name).string()));
  }
  // And nothing else it writes differs from the committed folder.
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir + "/ref")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir + "/ref");
    CAPTURE(rel.string());
    REQUIRE(fs::exists(reference / rel));
    CHECK(slurp(e.path().string()) == slurp((reference / rel).string()));
  }
}
