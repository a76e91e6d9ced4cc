// The committed reference study (apps/reference-run/study) is what this
// code makes of its committed summaries: `nasdqn report --study` on a copy
// rewrites study.md, study.csv, study.html, the performance profiles and
// the cost planes byte for byte. A change to the study report's output fails here until
// the reference is rebuilt (the command below), so the tree never holds a
// report that its own code would not write. Label "slow": one DP solve per
// scenario, seconds at -O3, much longer under -O0 and the sanitizers.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "cli_harness.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

TEST_CASE("reference study: nasdqn report --study rebuilds the committed files byte for byte") {
  INFO("after a change to the study report, rebuild the reference: "
       "build/run/apps/nasdqn report --study apps/reference-run/study");
  const fs::path reference = fs::path(NASDQN_SOURCE_DIR) / "apps/reference-run/study";
  REQUIRE(fs::exists(reference / "study.md"));
  const std::string dir = scratch_dir("reference_study");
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
