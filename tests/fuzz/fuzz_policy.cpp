// libFuzzer entry point for the policy blob loader (built by tools/fuzz with
// clang -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>

#include "policy_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nasdqn_fuzz::policy_one(data, size);
  return 0;
}
