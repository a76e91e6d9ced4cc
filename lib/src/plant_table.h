// The built-in plants' table: one entry of free functions per plant, the
// only place that lists them. nasdqn/plant.h's calls dispatch through it.
#pragma once

#include "nasdqn/plant.h"

namespace nasdqn {

struct PlantOps {
  const char* name;
  Status (*validate)(const PlantConfig& config);
  PlantSpec (*spec)(const PlantConfig& config);
  PlantState (*reset)(const PlantConfig& config, Rng& rng);
  void (*observe)(const PlantConfig& config, const PlantState& state, float* observation);
  PlantStep (*step)(const PlantConfig& config, PlantState* state, std::uint32_t action);
  Status (*check_state)(const PlantConfig& config, const PlantState& state);
  void (*synthetic)(const PlantConfig& config, const ProbeBox& box, Rng& rng, float* observation);
};

// One per plant file.
extern const PlantOps kPendulumPlant;
extern const PlantOps kCartPolePlant;
extern const PlantOps kMountainCarPlant;
extern const PlantOps kAcrobotPlant;
extern const PlantOps kExternalPlant;

// The entry of a kind; plant_validate has checked it is in the table.
const PlantOps& plant_ops(PlantKind kind);

}  // namespace nasdqn
