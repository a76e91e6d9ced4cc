// Prints the golden scenario's results in the format of
// tests/golden/golden_scenario.txt (used by tools/regen-golden).
#include <cstdio>

#include "support/golden_text.h"

int main() {
  static nasdqn_test::GoldenRun run;
  if (!nasdqn_test::run_golden(&run)) {
    std::fprintf(stderr, "golden scenario failed to run\n");
    return 1;
  }
  std::fputs(nasdqn_test::golden_text(run).c_str(), stdout);
  return 0;
}
