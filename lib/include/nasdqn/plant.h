// A plant the library can step itself: what a learner needs to know of it
// (its sizes, its observation box, its safe action, its per-step reward
// range, its time limit) and its dynamics as free functions, one table entry
// per built-in plant (lib/src/plant_table.cpp).
//
// The trainer, the greedy rollouts of grow, race and the report, the Q-drift
// probes and distillation's synthetic states all reach the plant through
// these calls, never through a plant's own functions, so a new built-in
// plant is one file and one table entry. A plant outside the library (a
// rig, a simulator of the caller's) is the `external` entry: its
// description is configuration (nasdqn/external_plant.h) and it is driven
// through trainer_act / trainer_tell.
#pragma once

#include <cstdint>

#include "nasdqn/acrobot.h"
#include "nasdqn/cartpole.h"
#include "nasdqn/external_plant.h"
#include "nasdqn/mountain_car.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/plant_limits.h"
#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace nasdqn {

enum class PlantKind : std::uint8_t {
  kPendulum = 0,  // the paper's inverted pendulum (nasdqn/pendulum.h)
  kCartPole = 1,  // CartPole-v1 (nasdqn/cartpole.h)
  kMountainCar = 2,  // MountainCar-v0 (nasdqn/mountain_car.h)
  kAcrobot = 3,      // Acrobot-v1 (nasdqn/acrobot.h)
  kExternal = 4,     // a plant outside the library, described by its config (nasdqn/external_plant.h)
};
constexpr int kPlantKindCount = 5;
// The kinds the library can step: 0 .. kSimulatedPlantCount - 1 (all but
// kExternal, which comes last).
constexpr int kSimulatedPlantCount = 4;

// Every built-in plant's configuration; a run uses the one `kind` names.
struct PlantConfig {
  PlantKind kind = PlantKind::kPendulum;
  PendulumConfig pendulum;
  CartPoleConfig cartpole;
  MountainCarConfig mountain_car;
  AcrobotConfig acrobot;
  ExternalPlantConfig external;
};

// Whether the library can step the plant (every kind but kExternal): what
// trainer_step, simulated rollouts and policy_evaluate need.
inline bool plant_simulated(const PlantConfig& config) {
  return static_cast<int>(config.kind) < kSimulatedPlantCount;
}

// The pendulum with these parameters as a plant configuration.
inline PlantConfig pendulum_plant(const PendulumConfig& pendulum) {
  PlantConfig c;
  c.kind = PlantKind::kPendulum;
  c.pendulum = pendulum;
  return c;
}

// What the learner and a deployment need to know of a plant.
struct PlantSpec {
  const char* name = "";            // "pendulum", "cartpole"
  const char* observation_names = "";  // the observation's values, comma-separated (a CSV header)
  std::uint32_t observation_size = 0;
  std::uint32_t action_count = 0;
  std::uint32_t state_size = 0;     // floats of PlantState::x in use
  // The box of observations the plant can produce (what a deployed policy's
  // observation check accepts, before its tolerance); an infinite bound
  // leaves that component to the finiteness check.
  float observation_low[kMaxObservationSize] = {};
  float observation_high[kMaxObservationSize] = {};
  std::uint32_t safe_action = 0;    // the action that adds no energy (answered for a refused reading)
  float reward_min = 0.0f;          // per step
  float reward_max = 0.0f;          // per step: grow's bound is horizon x reward_max
  std::uint32_t horizon = 0;        // steps before the time limit truncates an episode
  // The Gymnasium environment it follows ("CartPole-v1"; "" for the
  // paper's pendulum) and the mean return that counts as solving it there
  // (Gymnasium's reward_threshold); NaN when it has none (the pendulum is
  // judged against its optimum).
  const char* gymnasium_id = "";
  float solved_return = 0.0f;
};

// A built-in plant's state: `state_size` floats in the plant's own
// coordinates (the pendulum: theta, omega) and the steps of its episode.
struct PlantState {
  float x[kMaxPlantStateSize] = {};
  std::uint32_t t = 0;
};

struct PlantStep {
  float observation[kMaxObservationSize];  // of the state after the step
  float reward;
  bool terminated;  // a terminal state: no bootstrap
  bool truncated;   // the time limit
};

// Where synthetic states are drawn (the Q-drift probes, distillation's box
// draws): the pendulum's theta ~ U(-theta, theta), omega ~ U(-omega, omega).
struct ProbeBox {
  float theta = 0.0f;  // rad
  float omega = 0.0f;  // rad/s
};

// "pendulum", "cartpole", "mountaincar", "acrobot", "external"; "unknown" for a kind
// outside the table.
const char* plant_name(PlantKind kind);

// The kind of a plant name; false (and *kind untouched) for an unknown name.
bool plant_from_name(const char* name, PlantKind* kind);

// The kind known and its configuration valid.
Status plant_validate(const PlantConfig& config);

// The description of a valid configuration.
PlantSpec plant_spec(const PlantConfig& config);

// A start state drawn from `rng` (the plant's own order of draws).
PlantState plant_reset(const PlantConfig& config, Rng& rng);

// The observation of a state (observation_size floats).
void plant_observe(const PlantConfig& config, const PlantState& state, float* observation);

// One step of a valid state with an action below action_count (unchecked:
// the hot path's inputs are the plant's own). truncated when the step
// reaches the horizon.
PlantStep plant_step(const PlantConfig& config, PlantState* state, std::uint32_t action);

// Whether a state is one the plant can be in (finite, within its bounds,
// t within the horizon): what a checkpoint's or a caller's state must be.
Status plant_check_state(const PlantConfig& config, const PlantState& state);

// One synthetic observation from `box`, drawn from `rng`.
void plant_synthetic_observation(const PlantConfig& config, const ProbeBox& box, Rng& rng, float* observation);

}  // namespace nasdqn
