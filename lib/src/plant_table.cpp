#include "plant_table.h"

#include "dassert.h"
#include "names_equal.h"

namespace nasdqn {
namespace {

// Indexed by PlantKind.
const PlantOps* const kPlants[kPlantKindCount] = {
    &kPendulumPlant,
    &kCartPolePlant,
    &kMountainCarPlant,
    &kAcrobotPlant,
    &kExternalPlant,
};

bool known(PlantKind kind) { return static_cast<int>(kind) < kPlantKindCount; }

}  // namespace

const PlantOps& plant_ops(PlantKind kind) {
  NASDQN_DASSERT(known(kind));
  return *kPlants[static_cast<int>(kind)];
}

const char* plant_name(PlantKind kind) { return known(kind) ? plant_ops(kind).name : "unknown"; }

bool plant_from_name(const char* name, PlantKind* kind) {
  if (name == nullptr || kind == nullptr) return false;
  for (int k = 0; k < kPlantKindCount; ++k) {
    if (names_equal(name, kPlants[k]->name)) {
      *kind = static_cast<PlantKind>(k);
      return true;
    }
  }
  return false;
}

Status plant_validate(const PlantConfig& c) {
  if (!known(c.kind)) return make_error(StatusCode::kInvalidArgument, "plant must be pendulum, cartpole, mountaincar, acrobot or external");
  return plant_ops(c.kind).validate(c);
}

PlantSpec plant_spec(const PlantConfig& c) { return plant_ops(c.kind).spec(c); }

PlantState plant_reset(const PlantConfig& c, Rng& rng) { return plant_ops(c.kind).reset(c, rng); }

void plant_observe(const PlantConfig& c, const PlantState& s, float* observation) {
  plant_ops(c.kind).observe(c, s, observation);
}

PlantStep plant_step(const PlantConfig& c, PlantState* s, std::uint32_t action) {
  return plant_ops(c.kind).step(c, s, action);
}

Status plant_check_state(const PlantConfig& c, const PlantState& s) { return plant_ops(c.kind).check_state(c, s); }

void plant_synthetic_observation(const PlantConfig& c, const ProbeBox& box, Rng& rng, float* observation) {
  plant_ops(c.kind).synthetic(c, box, rng, observation);
}

}  // namespace nasdqn
