// The learner learns (label: slow). The fixed 3x64 agent with the paper's
// defaults must push its 50-episode mean return above 150 within 400
// episodes. For calibration, a PyTorch implementation of the same
// configuration crossed 150 at episode ~176.
#include <doctest/doctest.h>

#include <vector>

#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;

TEST_CASE("fixed 3x64: 50-episode mean return exceeds 150 within 400 episodes") {
  TrainerConfig c;
  c.agent = AgentKind::kFixed;
  c.fixed_arch = fixed_medium();
  c.seed = 1;
  c.total_episodes = 400;
  nasdqn_test::TrainerBox box(c);
  std::vector<float> returns;
  TrainerSink sink;
  sink.context = &returns;
  sink.on_episode = [](void* ctx, const EpisodeRecord& r) {
    static_cast<std::vector<float>*>(ctx)->push_back(r.episode_return);
  };
  int crossed_at = 0;
  while (!trainer_finished(*box) && crossed_at == 0) {
    trainer_run_episode(*box, &sink);
    const std::size_t n = returns.size();
    if (n >= 50) {
      double sum = 0;
      for (std::size_t k = n - 50; k < n; ++k) sum += returns[k];
      if (sum / 50 > 150.0) crossed_at = static_cast<int>(n);
    }
  }
  MESSAGE("50-episode mean first exceeded 150 at episode " << crossed_at);
  CHECK(crossed_at > 0);
  CHECK(crossed_at <= 400);
}
