// Resident memory is flat in the number of episodes: a 2000-episode run of
// the app holds as much private (anonymous) memory at its end as after
// episode 200.
//
// What could make it grow, and what this catches: storage touched lazily
// (the replay ring fills for the first ~250 episodes of the default
// protocol, so its untouched pages would become resident late: about
// 0.35 MiB for the last 10,000 of 50,000 transitions), anything the app
// accumulates per episode or per decision (records kept in memory instead
// of streamed to the CSVs), or a buffer per checkpoint (one every 50
// episodes; a checkpoint grows with the ring's fill, and allocating it per
// save left the largest one in the heap: +1.4 MiB after episode 200, before
// the run loop kept one buffer of checkpoint_capacity). The NAS run adds
// the architecture switches (one every 200 episodes, each with a replay
// prune).
#include <doctest/doctest.h>

#include <string>

#include "cli_harness.h"
#include "report/json_mini.h"

using namespace nasdqn_app_test;

namespace {

// Private memory (MiB) after the early episode and at the end of the run.
void check_flat(const std::string& args, const std::string& stem) {
  const std::string dir = scratch_dir("memory-" + stem);
  // A progress line every second (not every 30 s): the run's other thread
  // then prints while it runs, on a fast machine as on a slow one, and what
  // it allocates must not show as growth either.
  const Outcome o = run_cli("train " + args + " --episodes 2000 --out m", dir, "NASDQN_PROGRESS_SECONDS=1");
  REQUIRE(o.exit_code == 0);
  nasdqn_app::JsonValue run;
  std::string error;
  REQUIRE(nasdqn_app::parse_json(slurp(dir + "/m/runs/" + stem + "-run.json"), &run, &error));
  double at = 0, early = -1, end = -1;
  REQUIRE(nasdqn_app::json_member_number(run, "private_rss_early_episode", &at));
  REQUIRE(nasdqn_app::json_member_number(run, "private_rss_mib_early", &early));
  REQUIRE(nasdqn_app::json_member_number(run, "private_rss_mib_end", &end));
  CAPTURE(early);
  CAPTURE(end);
  CHECK(at == 200.0);
  CHECK(early > 0.0);
  // Anonymous pages counted exactly (smaps_rollup). Measured: no page of
  // growth; two 4 KiB pages are allowed for the C library's bookkeeping,
  // plus the rounding of run.json's MiB to 3 decimals (each sample off by
  // up to 0.0005 MiB).
  CHECK(end - early <= 8.0 / 1024.0 + 0.001);
}

}  // namespace

TEST_CASE("resident memory: no growth between episode 200 and episode 2000 of a fixed-network run") {
  // The paper's protocol length with the small network (the fastest to
  // train); every other setting is the default, including the 50,000-slot
  // replay ring and a checkpoint every 50 episodes.
  check_flat("--agent small --seed 1", "small-seed1");
}

TEST_CASE("resident memory: no growth between episode 200 and episode 2000 of a NAS-DQN run") {
  // The default protocol's switches every 200 episodes over a search space
  // cut to the 2x32 ReLU and leaky-ReLU networks, to keep it quick.
  check_flat("--agent nas --seed 1 --set space.layers=2 --set space.units=32 --set space.activations=relu,leaky_relu",
             "nas-seed1");
}
