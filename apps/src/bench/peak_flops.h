// The core's own peak for the arithmetic nasdqn's kernels may use: separate
// multiplies and adds (no fused multiply-add, which determinism forbids) on
// vectors of the widest width this build targets, over enough independent
// chains to hide the latency. The benchmark reports kernel speed as a share
// of this figure, measured in the same run on the same core.
#pragma once

#include <cstddef>

namespace nasdqn_app {

struct PeakResult {
  double gflop_per_s = 0;
  std::size_t lanes = 1;  // floats per vector in this build
};

PeakResult measure_peak_flops(double seconds);

}  // namespace nasdqn_app
