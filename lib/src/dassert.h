// NASDQN_DASSERT(condition): an invariant of lib/, checked in debug builds
// (NDEBUG not defined: the Debug presets, the clang -O0 leg of tools/test)
// and compiled out otherwise, so the run phase stays free of checks. lib/
// cannot print or throw; a broken invariant traps (__builtin_trap: SIGILL
// on a host, an undefined-instruction fault on a Cortex-M) where a debugger
// stops. Only for what init has already guaranteed; anything a caller can
// get wrong is a Status.
#pragma once

#if defined(NDEBUG)
#define NASDQN_DASSERT(condition) ((void)0)
#else
#define NASDQN_DASSERT(condition) ((condition) ? (void)0 : __builtin_trap())
#endif
