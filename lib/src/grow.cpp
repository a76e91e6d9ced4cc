#include "nasdqn/grow.h"

#include "checks.h"
#include "nasdqn/transfer.h"

namespace nasdqn {

Status arch_ladder_validate(const ArchLadder& ladder) {
  if (ladder.size < 1u || ladder.size > kMaxLadderRungs) {
    return make_error(StatusCode::kInvalidArgument, "grow.ladder must hold 1..8 shapes");
  }
  for (std::uint16_t k = 0; k < ladder.size; ++k) {
    if (!arch_validate(ladder.rungs[k]).ok()) {
      return make_error(StatusCode::kInvalidArgument,
                        "grow.ladder holds an invalid shape (layers 1..8, units 1..1024)");
    }
  }
  for (std::uint16_t k = 1; k < ladder.size; ++k) {
    const ArchConfig& from = ladder.rungs[k - 1];
    const ArchConfig& to = ladder.rungs[k];
    if (from == to || to.units < from.units || to.layers < from.layers) {
      return make_error(StatusCode::kInvalidArgument,
                        "grow.ladder must grow strictly at every step (more layers or units, never fewer)");
    }
    if (from.activation != to.activation) {
      return make_error(StatusCode::kInvalidArgument,
                        "grow.ladder step changes the activation (no exact growth does)");
    }
    if (!transfer_is_exact(from, to)) {
      return make_error(StatusCode::kInvalidArgument,
                        "grow.ladder step is not exact (tanh and leaky_relu may only widen, not deepen)");
    }
  }
  return ok_status();
}

Status grow_config_validate(const GrowConfig& c) {
  NASDQN_RETURN_IF_ERROR(arch_ladder_validate(c.ladder));
  if (c.interval_episodes < 1u) {
    return make_error(StatusCode::kInvalidArgument, "grow.interval must be >= 1");
  }
  if (c.eval_episodes < 1u || c.eval_episodes > kMaxGrowEvalEpisodes) {
    return make_error(StatusCode::kInvalidArgument, "grow.eval_episodes must be in 1..256");
  }
  if (c.patience > kMaxGrowPatience) {
    return make_error(StatusCode::kInvalidArgument, "grow.patience must be in 0..16");
  }
  NASDQN_RETURN_IF_ERROR(check_in_range(c.plateau_tolerance, 0.0f, 1.0f,
                                        "grow.plateau_tolerance must be finite and in [0, 1]"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_on_growth, 0.0f, 1.0f,
                                        "grow.epsilon_on_growth must be finite and in [0, 1]"));
  return ok_status();
}

}  // namespace nasdqn
