// The floating-point environment checks of lib/float_env.h, compiled once.
// Every lib/ source is compiled with the same flags (lib/CMakeLists.txt, and
// the flags audit test over compile_commands.json fails on any file built
// with a fast-math flag or without -ffp-contract=off), so what holds for
// this translation unit holds for all of them.
#include "float_env.h"
