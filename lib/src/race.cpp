#include "nasdqn/race.h"

#include "checks.h"

namespace nasdqn {

Status race_config_validate(const RaceConfig& c) {
  if (c.challengers > kMaxChallengers) {
    return make_error(StatusCode::kCapacityExceeded,
                      "race.challengers must be in 0..4 (kMaxChallengers, the candidates' storage is fixed at compile time)");
  }
  if (c.interval_episodes < 1u) {
    return make_error(StatusCode::kInvalidArgument, "race.interval must be >= 1");
  }
  if (c.eval_episodes < 1u || c.eval_episodes > kMaxRaceEvalEpisodes) {
    return make_error(StatusCode::kInvalidArgument, "race.eval_episodes must be in 1..256");
  }
  if (static_cast<int>(c.nomination) >= kRaceNominationCount) {
    return make_error(StatusCode::kInvalidArgument, "race.nomination must be learned or uniform");
  }
  if (static_cast<int>(c.restart) >= kRaceRestartCount) {
    return make_error(StatusCode::kInvalidArgument, "race.restart must be distill or scratch");
  }
  return ok_status();
}

Status select_config_validate(const SelectConfig& c) {
  return check_non_negative(c.cost_weight,
                            "select.cost_weight must be finite and >= 0 (return per 1,000 MACs per action)");
}

const char* race_nomination_name(RaceNomination n) {
  return n == RaceNomination::kUniform ? "uniform" : "learned";
}

const char* race_restart_name(RaceRestart r) { return r == RaceRestart::kScratch ? "scratch" : "distill"; }

}  // namespace nasdqn
