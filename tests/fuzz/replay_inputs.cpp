// Runs every file given on the command line (or in the directories given)
// through the fuzz target: the regression test for inputs a fuzz run once
// crashed on (tests/fuzz/regressions/), and `--seeds DIR` writes the seed
// corpus of real checkpoints for tools/fuzz.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "checkpoint_target.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--seeds") {
    fs::create_directories(argv[2]);
    std::vector<std::uint8_t> buf(1 << 20);
    int n = 0;
    for (std::uint32_t steps : {0u, 5u, 17u, 20u, 33u, 40u, 61u, 79u}) {
      const std::size_t len = nasdqn_fuzz::make_seed(steps, buf.data(), buf.size());
      if (len == 0) return 1;
      std::ofstream(std::string(argv[2]) + "/seed-" + std::to_string(steps), std::ios::binary)
          .write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(len));
      ++n;
    }
    std::printf("wrote %d seed checkpoints to %s\n", n, argv[2]);
    return 0;
  }
  int count = 0;
  for (int a = 1; a < argc; ++a) {
    std::vector<fs::path> files;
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
      nasdqn_fuzz::load_one(data.data(), data.size());
      ++count;
    }
  }
  std::printf("replayed %d inputs through the checkpoint loader: no crash\n", count);
  return 0;
}
