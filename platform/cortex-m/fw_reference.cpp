// The reference firmware: what a product built on nasdqn looks like, and
// the image the size report measures (tests/golden/size.txt). One NAS-DQN
// agent of the MCU profile trains on the pendulum in a static storage block
// with a static Trainer; every episode and architecture decision goes out
// as one line of text through port_write() (here the board's UART). No
// printf, no heap: it is linked with malloc, _malloc_r and _sbrk wrapped and
// no wrapper defined, so any reference to them fails the link.
#include <cstdint>

#include "nasdqn/mcu_profile.h"
#include "nasdqn/trainer.h"
#include "port.h"
#include "text.h"

namespace {
nasdqn::Trainer g_trainer;
alignas(nasdqn::kStorageAlignment) unsigned char g_storage[nasdqn::kMcuStorageBytes];

std::uint32_t float_bits(float f) {
  std::uint32_t u;
  __builtin_memcpy(&u, &f, sizeof u);
  return u;
}

void on_episode(void*, const nasdqn::EpisodeRecord& r) {
  char num[11];
  char bits[9];
  fw::dec32(r.episode, num);
  fw::hex32(float_bits(r.episode_return), bits);
  port_write("episode ");
  port_write(num);
  port_write(" return ");
  port_write(bits);
  fw::dec32(r.arch_index, num);
  port_write(" arch ");
  port_write(num);
  port_write("\n");
}

void on_decision(void*, const nasdqn::DecisionRecord& r) {
  char num[11];
  fw::dec32(r.update, num);
  port_write("decision ");
  port_write(num);
  fw::dec32(r.sample.chosen, num);
  port_write(" chose ");
  port_write(num);
  port_write(r.switched ? " switched\n" : " kept\n");
}
}  // namespace

int main() {
  const nasdqn::Status s =
      nasdqn::trainer_init(&g_trainer, nasdqn::mcu_profile_config(0), g_storage, sizeof g_storage);
  if (!s.ok()) {
    port_write("init failed: ");
    port_write(s.message);
    port_write("\n");
    return 1;
  }
  nasdqn::TrainerSink sink;
  sink.on_episode = on_episode;
  sink.on_decision = on_decision;
  while (!nasdqn::trainer_finished(g_trainer)) nasdqn::trainer_step(g_trainer, &sink);
  port_write("done\n");
  return 0;
}
