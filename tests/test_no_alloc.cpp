// No allocation after init: every global operator new/delete form is
// replaced and malloc/calloc/realloc/free are wrapped at link time
// (-Wl,--wrap=...), all counting calls while armed. The trainer of each
// agent kind is built unarmed, then run through several intervals (with
// architecture switches) armed; the count must stay zero.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#include "nasdqn/golden.h"
#include "nasdqn/trainer.h"

namespace {
volatile bool g_armed = false;
volatile long g_calls = 0;
inline void note() {
  if (g_armed) g_calls = g_calls + 1;
}
}  // namespace

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void __real_free(void*);
void* __wrap_malloc(std::size_t n) { note(); return __real_malloc(n); }
void* __wrap_calloc(std::size_t n, std::size_t s) { note(); return __real_calloc(n, s); }
void* __wrap_realloc(void* p, std::size_t n) { note(); return __real_realloc(p, n); }
void __wrap_free(void* p) { if (p != nullptr) note(); __real_free(p); }
}

void* operator new(std::size_t n) { note(); void* p = __real_malloc(n ? n : 1); if (!p) throw std::bad_alloc(); return p; }
void* operator new[](std::size_t n) { note(); void* p = __real_malloc(n ? n : 1); if (!p) throw std::bad_alloc(); return p; }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { note(); return __real_malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { note(); return __real_malloc(n ? n : 1); }
void operator delete(void* p) noexcept { if (p) note(); __real_free(p); }
void operator delete[](void* p) noexcept { if (p) note(); __real_free(p); }
void operator delete(void* p, std::size_t) noexcept { if (p) note(); __real_free(p); }
void operator delete[](void* p, std::size_t) noexcept { if (p) note(); __real_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { if (p) note(); __real_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { if (p) note(); __real_free(p); }

using namespace nasdqn;

TEST_CASE("the counters work: an armed allocation is counted") {
  g_calls = 0;
  g_armed = true;
  // Through volatile pointers so the compiler cannot elide the pairs.
  static void* volatile sink_p;
  static int* volatile sink_q;
  sink_p = std::malloc(16);
  std::free(sink_p);
  sink_q = new int(3);
  delete sink_q;
  g_armed = false;
  CHECK(g_calls == 4);
}

TEST_CASE("no allocation after init, for every golden agent, across switches, growths and races") {
  alignas(64) static unsigned char storage[1u << 22];  // 4 MiB, static: not the heap
  static Trainer trainer;
  for (std::uint32_t agent = 0; agent < kGoldenAgentCount; ++agent) {
    TrainerConfig c = golden_config(agent);
    c.total_episodes = 12;
    c.interval_episodes = 2;  // six architecture updates, grow checks or race evaluations
    c.grow.interval_episodes = 2;
    c.race.interval_episodes = 2;
    std::size_t bytes = 0;
    REQUIRE(trainer_storage_bytes(c, &bytes).ok());
    REQUIRE(bytes <= sizeof storage);
    REQUIRE(trainer_init(&trainer, c, storage, sizeof storage).ok());

    g_calls = 0;
    g_armed = true;
    trainer_run(trainer, nullptr);
    g_armed = false;
    const long calls = g_calls;

    CAPTURE(agent);
    CHECK(calls == 0);
    CHECK(trainer.episodes_done == 12u);
    CHECK(trainer.arch_updates == 6u);
    if (agent < 2) CHECK(trainer.switches >= 2u);
  }
}
