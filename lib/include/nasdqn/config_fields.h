// Every field of TrainerConfig, once: its name, its type, what it means and
// where it goes. This table is the only list of configuration fields; the
// checkpoint's configuration block, the host app's `--set`, config.json and
// `nasdqn params`, the C API's mapping of nasdqn_trainer_config and the
// study combiner's key list are all read from it. Adding a parameter is one
// line in lib/src/config_fields.cpp (and its member in its Config struct,
// with its default there: the table never states a default, a reader takes
// it from TrainerConfig{}).
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/trainer.h"

namespace nasdqn {

enum class FieldType : std::uint8_t {
  kF32,     // float
  kU32,     // std::uint32_t
  kU64,     // std::uint64_t
  kBool,    // bool
  kEnum,    // an enum class over std::uint8_t, named by enum_name
  kArch,    // ArchConfig
  kSpace,   // SearchSpace, every configuration in order
  kLadder,  // ArchLadder, its rungs in order
  // float[kMaxObservationSize], one value per observation of the external
  // plant (its first external.observations entries; the rest are 0): set
  // and shown as a comma list.
  kObservationList,
  // Views of `space` as a Cartesian product's factor lists (in
  // first-appearance order): set and shown, never stored, because the
  // space they view is.
  kSpaceLayers,
  kSpaceUnits,
  kSpaceActivations,
};

// When a field appears in a run's config.json. A file holds what changes a
// run's result, and a pendulum run's file is what it was before the fields
// that only other plants or options use existed.
enum class FieldInFile : std::uint8_t {
  kAlways,
  kNever,         // per run (the seed) or set by the agent, not by --set
  kIfNotDefault,  // only when it differs from TrainerConfig{}
  kIfPlant,       // only when the run's plant is one of `plants`
};

struct ConfigField {
  const char* name;  // "dqn.gamma": the --set and config.json name
  FieldType type;
  const char* help;  // one line, without the default (readers take it from TrainerConfig{})
  void* (*at)(TrainerConfig& config);  // the member; its C++ type follows from `type`
  // kEnum: the name of a value below enum_count (the --set word).
  const char* (*enum_name)(std::uint8_t value);
  std::uint8_t enum_count;
  bool settable;     // by name (--set); false: the agent preset decides it
  bool stored;       // in the checkpoint's configuration block
  FieldInFile in_file;
  std::uint8_t agents;  // bit (1 << AgentKind) of each agent that reads it; 0: every agent
  std::uint8_t plants;  // bit (1 << PlantKind) of each plant it belongs to; 0: not a plant's
  // The value of runs made before the field existed: a file without the
  // field means this ("" when no such runs exist).
  const char* absent_value;
  // Where nasdqn_trainer_config holds it (bool and enum as uint32_t, the
  // others as their own type), or -1 when the C struct leaves it at its
  // default. Copied only for the agents that read it.
  std::int16_t c_offset;
};

// The table, in its one order (the order of `nasdqn params`, of
// config.json and of the checkpoint's configuration block).
const ConfigField* config_fields(std::size_t* count);

// A 64-bit fingerprint of the stored fields (names, types and order): what
// a checkpoint records so that a build with another table refuses it.
std::uint64_t config_fields_fingerprint();

// The field called `name`, or null.
const ConfigField* config_field_find(const char* name);

// Whether `field` matters to a run of `agent`.
inline bool config_field_used_by(const ConfigField& field, AgentKind agent) {
  return field.agents == 0 || (field.agents >> static_cast<unsigned>(agent) & 1u) != 0;
}

// The member of a scalar field (the caller knows its type from field.type).
inline float& field_f32(const ConfigField& f, TrainerConfig& c) { return *static_cast<float*>(f.at(c)); }
inline std::uint32_t& field_u32(const ConfigField& f, TrainerConfig& c) { return *static_cast<std::uint32_t*>(f.at(c)); }
inline std::uint64_t& field_u64(const ConfigField& f, TrainerConfig& c) { return *static_cast<std::uint64_t*>(f.at(c)); }
inline bool& field_bool(const ConfigField& f, TrainerConfig& c) { return *static_cast<bool*>(f.at(c)); }
// An enum class over std::uint8_t, read and written through its bytes.
inline std::uint8_t& field_enum(const ConfigField& f, TrainerConfig& c) { return *static_cast<std::uint8_t*>(f.at(c)); }

}  // namespace nasdqn
