// libFuzzer entry point for the run-directory readers and the report code
// behind them (built by tools/fuzz with clang -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>

#include "run_dir_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nasdqn_fuzz::run_dir_one(data, size);
  return 0;
}
