#include "support/golden_text.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace nasdqn_test {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

bool run_golden(GoldenRun* out, nasdqn::PlantKind plant) {
  const std::size_t bytes = nasdqn::golden_storage_bytes();
  void* block = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
  bool ok = block != nullptr;
  for (std::uint32_t a = 0; ok && a < nasdqn::kGoldenAgentCount; ++a) {
    ok = nasdqn::golden_run_agent(a, block, bytes, &out->agents[a], nasdqn::GoldenDriver::kStep, plant).ok();
  }
  std::free(block);
  if (ok) out->combined = nasdqn::golden_combined_hash(out->agents, nasdqn::kGoldenAgentCount);
  return ok;
}

std::string golden_text(const GoldenRun& run) {
  std::string text =
      "# nasdqn golden scenario (lib/src/golden.cpp). Regenerate only with tools/regen-golden\n"
      "# and explain in the commit why the numbers moved.\n";
  for (std::uint32_t a = 0; a < run.count; ++a) {
    const nasdqn::GoldenAgentResult& r = run.agents[a];
    char line[256];
    std::snprintf(line, sizeof line, "agent %s hash %s episodes %s decisions %s weights %s switches %u\n",
                  nasdqn::golden_agent_name(a), hex64(r.hash).c_str(), hex64(r.episodes_hash).c_str(),
                  hex64(r.decisions_hash).c_str(), hex64(r.weights_hash).c_str(), r.switches);
    text += line;
    text += std::string("returns ") + nasdqn::golden_agent_name(a);
    for (std::uint32_t e = 0; e < nasdqn::kGoldenEpisodes; ++e) {
      std::uint32_t bits;
      std::memcpy(&bits, &r.returns[e], sizeof bits);
      std::snprintf(line, sizeof line, " %08x", bits);
      text += line;
    }
    text += "\n";
  }
  text += "golden " + hex64(run.combined) + "\n";
  return text;
}

std::string cartpole_golden_text(const GoldenRun& run) {
  std::string text = golden_text(run);
  for (int line = 0; line < 2 && !text.empty() && text[0] == '#'; ++line) text.erase(0, text.find('\n') + 1);
  return "# nasdqn golden scenario on CartPole-v1 (lib/src/golden.cpp, horizon 40). Regenerate only with\n"
         "# tools/regen-golden and explain in the commit why the numbers moved.\n" +
         text;
}

}  // namespace nasdqn_test
