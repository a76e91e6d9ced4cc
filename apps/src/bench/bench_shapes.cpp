#include "bench/bench_shapes.h"

namespace nasdqn_app {

std::vector<nasdqn::ArchConfig> bench_shapes(nasdqn::Activation act, const std::string& only) {
  std::vector<nasdqn::ArchConfig> shapes;
  for (const std::uint16_t layers : {std::uint16_t{2}, std::uint16_t{3}, std::uint16_t{4}}) {
    for (const std::uint16_t units : {std::uint16_t{32}, std::uint16_t{64}, std::uint16_t{128}}) {
      if (!only.empty() && only != std::to_string(layers) + "x" + std::to_string(units)) continue;
      shapes.push_back(nasdqn::ArchConfig{layers, units, act});
    }
  }
  return shapes;
}

}  // namespace nasdqn_app
