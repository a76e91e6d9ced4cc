// Runs files through one fuzz target: the regression test for inputs a
// fuzz run once crashed on (tests/fuzz/regressions/TARGET/), and the seed
// corpus writer for tools/fuzz.
//
//   fuzz_replay TARGET --seeds DIR   write TARGET's seed corpus (real files) into DIR
//   fuzz_replay TARGET PATH...       every file given, or in each directory given
//
// TARGET is checkpoint, policy or run_dir (the last only when built with
// the app's report code, NASDQN_FUZZ_RUN_DIR). The fixture run directory
// the seeds come from is NASDQN_FUZZ_FIXTURES.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "checkpoint_target.h"
#include "policy_target.h"
#ifdef NASDQN_FUZZ_RUN_DIR
#include "run_dir_target.h"
#endif

namespace fs = std::filesystem;

namespace {

bool checkpoint_seeds(const std::string& dir, int* count) { return nasdqn_fuzz::write_checkpoint_seeds(dir, count); }
bool policy_seeds(const std::string& dir, int* count) {
  return nasdqn_fuzz::write_policy_seeds(dir, NASDQN_FUZZ_FIXTURES, count);
}
#ifdef NASDQN_FUZZ_RUN_DIR
bool run_dir_seeds(const std::string& dir, int* count) {
  return nasdqn_fuzz::write_run_dir_seeds(dir, NASDQN_FUZZ_FIXTURES, count);
}
#endif

struct Target {
  const char* name;
  const char* what;
  void (*run)(const std::uint8_t*, std::size_t);
  bool (*write_seeds)(const std::string&, int*);
};

const Target kTargets[] = {
    {"checkpoint", "the checkpoint loader", nasdqn_fuzz::checkpoint_one, checkpoint_seeds},
    {"policy", "the policy blob loader", nasdqn_fuzz::policy_one, policy_seeds},
#ifdef NASDQN_FUZZ_RUN_DIR
    {"run_dir", "the run-directory readers and the report", nasdqn_fuzz::run_dir_one, run_dir_seeds},
#endif
};

int usage() {
  std::fprintf(stderr, "usage: fuzz_replay TARGET --seeds DIR | fuzz_replay TARGET PATH...\nTARGET:");
  for (const Target& t : kTargets) std::fprintf(stderr, " %s", t.name);
  std::fprintf(stderr, "\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const Target* target = nullptr;
  for (const Target& t : kTargets) {
    if (std::string(argv[1]) == t.name) target = &t;
  }
  if (target == nullptr) return usage();
  if (argc == 4 && std::string(argv[2]) == "--seeds") {
    fs::create_directories(argv[3]);
    int n = 0;
    if (!target->write_seeds(argv[3], &n)) {
      std::fprintf(stderr, "fuzz_replay %s: cannot make the seeds (fixtures in %s)\n", target->name,
                   NASDQN_FUZZ_FIXTURES);
      return 1;
    }
    std::printf("wrote %d seeds for %s to %s\n", n, target->what, argv[3]);
    return 0;
  }
  int count = 0;
  for (int a = 2; a < argc; ++a) {
    std::vector<fs::path> files;
    if (!fs::exists(argv[a])) {
      std::fprintf(stderr, "fuzz_replay %s: %s does not exist\n", target->name, argv[a]);
      return 1;
    }
    if (fs::is_directory(argv[a])) {
      for (const auto& e : fs::directory_iterator(argv[a])) {
        if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
      }
    } else {
      files.emplace_back(argv[a]);
    }
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      target->run(data.data(), data.size());
      ++count;
    }
  }
  std::printf("replayed %d inputs through %s: no crash\n", count, target->what);
  return 0;
}
