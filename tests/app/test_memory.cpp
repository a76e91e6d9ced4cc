// Resident memory is flat in the number of episodes: a 2000-episode run of
// the app holds as many resident pages at its end as after episode 200.
//
// What could make it grow, and what this catches: storage touched lazily
// (the replay ring fills for the first ~250 episodes of the default
// protocol, so its untouched pages would become resident late: about
// 0.35 MiB for the last 10,000 of 50,000 transitions), anything the app
// accumulates per episode or per decision (records kept in memory instead
// of streamed to the CSVs), or a buffer per checkpoint (one every 50
// episodes; a checkpoint grows with the ring's fill, and allocating it per
// save left the largest one in the heap: +1.4 MiB after episode 200, before
// the run loop kept one buffer of checkpoint_capacity).
#include <doctest/doctest.h>

#include <string>

#include "cli_harness.h"
#include "json_mini.h"
#include "run_one.h"

using namespace nasdqn_app_test;

TEST_CASE("resident memory: no growth between episode 200 and episode 2000 of a run") {
  const std::string dir = scratch_dir("memory");
  // The paper's protocol length with the small network (the fastest to
  // train); every other setting is the default, including the 50,000-slot
  // replay ring and a checkpoint every 50 episodes.
  const Outcome o = run_cli("train --agent small --seed 1 --episodes 2000 --out m", dir);
  REQUIRE(o.exit_code == 0);
  nasdqn_app::JsonValue run;
  std::string error;
  REQUIRE(nasdqn_app::parse_json(slurp(dir + "/m/runs/small-seed1-run.json"), &run, &error));
  double early = -1, end = -1;
  REQUIRE(nasdqn_app::json_member_number(run, "private_rss_mib_at_episode_" + std::to_string(nasdqn_app::kRssEarlyEpisode), &early));
  REQUIRE(nasdqn_app::json_member_number(run, "private_rss_mib_at_end", &end));
  CAPTURE(early);
  CAPTURE(end);
  CHECK(early > 0.0);
  // Private (not file-backed) pages only: code pages of paths that first
  // run late are not memory the run holds. Measured: 0 pages of growth;
  // two 4 KiB pages are allowed for the C library's own bookkeeping.
  CHECK(end - early <= 8.0 / 1024.0);
}
