// A plant outside the library as a table entry (nasdqn/external_plant.h):
// its description comes from its configuration, and the library holds no
// state of it. The calls that would step it are never reached through a
// valid trainer (trainer_step and the rollouts refuse an external plant,
// see plant_simulated); they answer an empty, ended episode so that no
// path can loop on them.
#include <limits>

#include "checks.h"
#include "nasdqn/external_plant.h"
#include "plant_table.h"

namespace nasdqn {
namespace {

// The CSV header of each size: o0, o0,o1, ...
const char* const kObservationNames[kMaxObservationSize] = {
    "o0", "o0,o1", "o0,o1,o2", "o0,o1,o2,o3", "o0,o1,o2,o3,o4", "o0,o1,o2,o3,o4,o5", "o0,o1,o2,o3,o4,o5,o6",
    "o0,o1,o2,o3,o4,o5,o6,o7"};

Status check_box(const float* low, const float* high, std::uint32_t size, const char* message) {
  for (std::uint32_t d = 0; d < kMaxObservationSize; ++d) {
    if (!is_finite(low[d]) || !is_finite(high[d])) return make_error(StatusCode::kNonFinite, message);
    if (d < size ? !(low[d] <= high[d]) : (low[d] != 0.0f || high[d] != 0.0f)) {
      return make_error(StatusCode::kInvalidArgument, message);
    }
  }
  return ok_status();
}

Status external_plant_validate(const PlantConfig& p) {
  const ExternalPlantConfig& c = p.external;
  if (c.observation_size < 1u || c.observation_size > kMaxObservationSize) {
    return make_error(StatusCode::kInvalidArgument, "external.observations must be in 1..8");
  }
  if (c.action_count < 2u || c.action_count > kMaxActionCount) {
    return make_error(StatusCode::kInvalidArgument, "external.actions must be in 2..8");
  }
  NASDQN_RETURN_IF_ERROR(check_box(c.low, c.high, c.observation_size,
                                   "external.low and external.high must be finite, one pair per observation with "
                                   "low < high (the largest float for an unbounded side)"));
  for (std::uint32_t d = 0; d < c.observation_size; ++d) {
    if (!(c.low[d] < c.high[d])) {
      return make_error(StatusCode::kInvalidArgument, "external.low must be below external.high in every observation");
    }
  }
  NASDQN_RETURN_IF_ERROR(check_box(c.probe_low, c.probe_high, c.observation_size,
                                   "external.probe_low and external.probe_high must be finite, one pair per "
                                   "observation with low <= high"));
  for (std::uint32_t d = 0; d < c.observation_size; ++d) {
    if (!is_finite(c.probe_high[d] - c.probe_low[d])) {
      return make_error(StatusCode::kInvalidArgument,
                        "external.probe_low and external.probe_high must span a finite width (synthetic states are "
                        "drawn within them)");
    }
  }
  if (c.safe_action >= c.action_count) {
    return make_error(StatusCode::kInvalidArgument, "external.safe_action must be below external.actions");
  }
  NASDQN_RETURN_IF_ERROR(check_finite(c.reward_min, "external.reward_min must be finite"));
  NASDQN_RETURN_IF_ERROR(check_finite(c.reward_max, "external.reward_max must be finite"));
  if (!(c.reward_min <= c.reward_max)) {
    return make_error(StatusCode::kInvalidArgument, "external.reward_min must be <= external.reward_max");
  }
  if (c.horizon == 0u) return make_error(StatusCode::kInvalidArgument, "external.horizon must be >= 1");
  NASDQN_RETURN_IF_ERROR(check_finite(c.solved_return, "external.solved_return must be finite"));
  return ok_status();
}

PlantSpec external_plant_spec(const PlantConfig& p) {
  const ExternalPlantConfig& c = p.external;
  PlantSpec s;
  s.name = "external";
  s.observation_names = kObservationNames[c.observation_size - 1u];
  s.observation_size = c.observation_size;
  s.action_count = c.action_count;
  s.state_size = 0;  // the plant's state is the caller's
  for (std::uint32_t d = 0; d < c.observation_size; ++d) {
    s.observation_low[d] = c.low[d];
    s.observation_high[d] = c.high[d];
  }
  s.safe_action = c.safe_action;
  s.reward_min = c.reward_min;
  s.reward_max = c.reward_max;
  s.horizon = c.horizon;
  s.gymnasium_id = "";
  const bool declared = c.solved_return > -std::numeric_limits<float>::max();
  s.solved_return = declared ? c.solved_return : std::numeric_limits<float>::quiet_NaN();
  return s;
}

PlantState external_plant_reset(const PlantConfig&, Rng&) { return PlantState{}; }

void external_plant_observe(const PlantConfig& p, const PlantState&, float* observation) {
  for (std::uint32_t d = 0; d < p.external.observation_size; ++d) observation[d] = 0.0f;
}

PlantStep external_plant_step(const PlantConfig& p, PlantState* s, std::uint32_t) {
  PlantStep out{};
  external_plant_observe(p, *s, out.observation);
  out.reward = 0.0f;
  out.terminated = true;
  out.truncated = false;
  return out;
}

// The library keeps no state of it: only the empty one.
Status external_plant_check_state(const PlantConfig&, const PlantState& s) {
  if (s.t != 0u) return make_error(StatusCode::kInvalidArgument, "an external plant's state is the caller's (t must be 0)");
  return ok_status();
}

void external_plant_synthetic(const PlantConfig& p, const ProbeBox&, Rng& rng, float* observation) {
  const ExternalPlantConfig& c = p.external;
  for (std::uint32_t d = 0; d < c.observation_size; ++d) observation[d] = rng_uniform(rng, c.probe_low[d], c.probe_high[d]);
}

}  // namespace

const PlantOps kExternalPlant = {"external",
                                 external_plant_validate,
                                 external_plant_spec,
                                 external_plant_reset,
                                 external_plant_observe,
                                 external_plant_step,
                                 external_plant_check_state,
                                 external_plant_synthetic};

}  // namespace nasdqn
