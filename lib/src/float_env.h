// Compile-time checks of the floating-point environment every lib/ source
// relies on. Compiled in one place, lib/src/float_env.cpp (see there why
// one translation unit speaks for all).
#pragma once

#include <cfloat>
#include <limits>

static_assert(std::numeric_limits<float>::is_iec559,
              "nasdqn needs IEEE-754 binary32 floats");
static_assert(sizeof(float) == 4, "nasdqn needs 32-bit floats");
// FLT_EVAL_METHOD 0: float expressions are evaluated in float, not in wider
// registers (x87). Wider intermediates would round differently per target.
static_assert(FLT_EVAL_METHOD == 0,
              "nasdqn needs FLT_EVAL_METHOD == 0 (use SSE2/NEON/VFP, not x87)");
#if defined(__FAST_MATH__)
#error "nasdqn must not be compiled with -ffast-math: it breaks determinism"
#endif
