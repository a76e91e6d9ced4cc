// libFuzzer entry point for the checkpoint loader (built by tools/fuzz with
// clang -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>

#include "checkpoint_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nasdqn_fuzz::checkpoint_one(data, size);
  return 0;
}
