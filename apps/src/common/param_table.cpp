#include "common/param_table.h"

#include <algorithm>

#include "common/text_parse.h"
#include "nasdqn/config_fields.h"

namespace nasdqn_app {
namespace {

using nasdqn::Activation;
using nasdqn::TrainerConfig;

using nasdqn::ConfigField;
using nasdqn::FieldType;

// Settable fields only: the preset ones (agent, fixed_arch, space) are the
// agent's.
const ConfigField* find(const std::string& name) {
  const ConfigField* f = nasdqn::config_field_find(name.c_str());
  return f != nullptr && f->settable ? f : nullptr;
}

std::vector<const ConfigField*> settable_fields() {
  std::size_t count = 0;
  const ConfigField* fields = nasdqn::config_fields(&count);
  std::vector<const ConfigField*> out;
  for (std::size_t k = 0; k < count; ++k) {
    if (fields[k].settable) out.push_back(&fields[k]);
  }
  return out;
}

// "a, b or c": the words an enum field takes.
std::string enum_words(const ConfigField& f, const char* last_separator) {
  std::string s;
  for (std::uint8_t v = 0; v < f.enum_count; ++v) {
    if (v > 0) s += v + 1 == f.enum_count ? last_separator : ", ";
    s += f.enum_name(v);
  }
  return s;
}

bool is_text(FieldType t) {
  return t != FieldType::kF32 && t != FieldType::kU32 && t != FieldType::kU64 && t != FieldType::kBool;
}

// A list of one value per observation (kObservationList): 1..8 floats,
// the rest of the array zeroed. An infinite value is stored as the
// largest float, the library's "unbounded" (nasdqn/external_plant.h).
bool parse_observation_list(const std::string& text, float* values) {
  std::vector<std::string> items;
  if (!split_list(text, &items) || items.empty() || items.size() > nasdqn::kMaxObservationSize) return false;
  float parsed[nasdqn::kMaxObservationSize] = {};
  for (std::size_t d = 0; d < items.size(); ++d) {
    float v = 0.0f;
    if (!parse_f32(items[d], &v) || v != v) return false;
    constexpr float kLargest = 3.40282347e+38f;
    parsed[d] = v > kLargest ? kLargest : v < -kLargest ? -kLargest : v;
  }
  for (std::uint32_t d = 0; d < nasdqn::kMaxObservationSize; ++d) values[d] = parsed[d];
  return true;
}

std::string observation_list_text(const TrainerConfig& c, const float* values) {
  const std::uint32_t size = std::min(std::max(c.plant.external.observation_size, 1u), nasdqn::kMaxObservationSize);
  std::string s;
  for (std::uint32_t d = 0; d < size; ++d) s += (d ? "," : "") + format_float(values[d]);
  return s;
}

// The factor lists of a cartesian space, in first-appearance order.
struct Factors {
  std::vector<std::uint16_t> layers, units;
  std::vector<Activation> acts;
};

Factors factors_of(const nasdqn::SearchSpace& s) {
  Factors f;
  for (std::uint16_t k = 0; k < s.size; ++k) {
    const nasdqn::ArchConfig& c = s.configs[k];
    if (std::find(f.layers.begin(), f.layers.end(), c.layers) == f.layers.end()) f.layers.push_back(c.layers);
    if (std::find(f.units.begin(), f.units.end(), c.units) == f.units.end()) f.units.push_back(c.units);
    if (std::find(f.acts.begin(), f.acts.end(), c.activation) == f.acts.end()) f.acts.push_back(c.activation);
  }
  return f;
}

bool rebuild_space(TrainerConfig& c, const Factors& f, std::string* error) {
  const std::size_t n = f.layers.size() * f.units.size() * f.acts.size();
  if (n == 0 || n > nasdqn::kMaxSearchSpace) {
    *error = "the search space must hold 1..64 configurations";
    return false;
  }
  c.space = nasdqn::cartesian_search_space(f.layers.data(), f.layers.size(), f.units.data(), f.units.size(),
                                           f.acts.data(), f.acts.size());
  return true;
}

bool parse_u16_list(const std::string& value, std::vector<std::uint16_t>* out) {
  std::vector<std::string> items;
  if (!split_list(value, &items)) return false;
  out->clear();
  for (const std::string& item : items) {
    std::uint32_t v = 0;
    if (!parse_u32(item, &v) || v == 0 || v > 65535) return false;
    out->push_back(static_cast<std::uint16_t>(v));
  }
  return true;
}

// "2x32-relu,2x64-relu": shapes as arch_name writes them.
bool parse_ladder(const std::string& value, nasdqn::ArchLadder* out) {
  std::vector<std::string> items;
  if (!split_list(value, &items) || items.empty() || items.size() > nasdqn::kMaxLadderRungs) return false;
  nasdqn::ArchLadder ladder{};
  for (const std::string& item : items) {
    if (!parse_arch_name(item, &ladder.rungs[ladder.size])) return false;
    ladder.size += 1u;
  }
  *out = ladder;
  return true;
}

std::string ladder_text(const nasdqn::ArchLadder& ladder) {
  std::string s;
  for (std::uint16_t k = 0; k < ladder.size; ++k) {
    char name[32];
    nasdqn::arch_name(ladder.rungs[k], name, sizeof name);
    s += (k ? "," : "") + std::string(name);
  }
  return s;
}

template <typename T>
std::string join(const std::vector<T>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + std::to_string(v[k]);
  return s;
}

}  // namespace

std::string param_words(const std::string& name) {
  const ConfigField* f = find(name);
  return f != nullptr && f->type == FieldType::kEnum ? enum_words(*f, " or ") : "";
}

std::vector<ParamInfo> list_params() {
  TrainerConfig defaults;
  std::vector<ParamInfo> out;
  for (const ConfigField* f : settable_fields()) {
    std::string help = f->help;
    if (f->type == FieldType::kEnum) {
      std::string words;
      for (std::uint8_t v = 0; v < f->enum_count; ++v) words += (v ? "|" : "") + std::string(f->enum_name(v));
      help = words + ", " + help;
    }
    const std::string value = f->type == FieldType::kF32 ? format_float_short(nasdqn::field_f32(*f, defaults))
                                                          : get_param(defaults, f->name);
    out.push_back(ParamInfo{f->name, help + " (default " + value + ")"});
  }
  return out;
}

bool set_param(TrainerConfig& c, const std::string& name, const std::string& value, std::string* error) {
  const ConfigField* f = find(name);
  if (f == nullptr) {
    *error = "unknown parameter '" + name + "' (see --help for the list)";
    return false;
  }
  const std::string bad = "malformed value '" + value + "' for " + name;
  switch (f->type) {
    case FieldType::kF32:
      if (!parse_f32(value, &nasdqn::field_f32(*f, c))) { *error = bad; return false; }
      return true;
    case FieldType::kU32:
      if (!parse_u32(value, &nasdqn::field_u32(*f, c))) { *error = bad; return false; }
      return true;
    case FieldType::kU64:
      if (!parse_u64(value, &nasdqn::field_u64(*f, c))) { *error = bad; return false; }
      return true;
    case FieldType::kBool:
      if (!parse_bool(value, &nasdqn::field_bool(*f, c))) { *error = bad; return false; }
      return true;
    case FieldType::kEnum:
      for (std::uint8_t v = 0; v < f->enum_count; ++v) {
        if (value == f->enum_name(v)) {
          nasdqn::field_enum(*f, c) = v;
          return true;
        }
      }
      *error = bad + " (" + enum_words(*f, " or ") + ")";
      return false;
    case FieldType::kSpaceLayers:
    case FieldType::kSpaceUnits: {
      Factors factors = factors_of(c.space);
      std::vector<std::uint16_t>& target = f->type == FieldType::kSpaceLayers ? factors.layers : factors.units;
      if (!parse_u16_list(value, &target)) { *error = bad; return false; }
      return rebuild_space(c, factors, error);
    }
    case FieldType::kSpaceActivations: {
      Factors factors = factors_of(c.space);
      std::vector<std::string> items;
      if (!split_list(value, &items)) { *error = bad; return false; }
      factors.acts.clear();
      for (const std::string& item : items) {
        Activation a;
        if (!parse_activation(item, &a)) { *error = bad + " (relu, tanh, leaky_relu)"; return false; }
        factors.acts.push_back(a);
      }
      return rebuild_space(c, factors, error);
    }
    case FieldType::kLadder: {
      nasdqn::ArchLadder ladder;
      if (!parse_ladder(value, &ladder)) {
        *error = bad + " (1..8 shapes such as 2x32-relu,2x64-relu)";
        return false;
      }
      const nasdqn::Status s = nasdqn::arch_ladder_validate(ladder);
      if (!s.ok()) {
        *error = name + "=" + value + ": " + s.message;
        return false;
      }
      *static_cast<nasdqn::ArchLadder*>(f->at(c)) = ladder;
      return true;
    }
    case FieldType::kObservationList:
      if (!parse_observation_list(value, static_cast<float*>(f->at(c)))) {
        *error = bad + " (1..8 comma-separated numbers, one per observation)";
        return false;
      }
      return true;
    case FieldType::kArch:
    case FieldType::kSpace: break;  // preset fields, never found by name
  }
  *error = bad;
  return false;
}

bool apply_set_arg(TrainerConfig& c, const std::string& arg, std::string* error) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--set takes name=value, got '" + arg + "'";
    return false;
  }
  return set_param(c, arg.substr(0, eq), arg.substr(eq + 1), error);
}

std::string get_param(const TrainerConfig& config, const std::string& name) {
  const ConfigField* f = find(name);
  if (f == nullptr) return "";
  TrainerConfig& c = const_cast<TrainerConfig&>(config);  // the accessors serve set and get
  switch (f->type) {
    case FieldType::kF32: return format_float(nasdqn::field_f32(*f, c));
    case FieldType::kU32: return std::to_string(nasdqn::field_u32(*f, c));
    case FieldType::kU64: return std::to_string(nasdqn::field_u64(*f, c));
    case FieldType::kBool: return nasdqn::field_bool(*f, c) ? "true" : "false";
    case FieldType::kEnum: return f->enum_name(nasdqn::field_enum(*f, c));
    case FieldType::kSpaceLayers: return join(factors_of(c.space).layers);
    case FieldType::kSpaceUnits: return join(factors_of(c.space).units);
    case FieldType::kSpaceActivations: {
      std::string s;
      for (Activation a : factors_of(c.space).acts) s += (s.empty() ? "" : ",") + std::string(nasdqn::activation_name(a));
      return s;
    }
    case FieldType::kLadder: return ladder_text(*static_cast<nasdqn::ArchLadder*>(f->at(c)));
    case FieldType::kObservationList: return observation_list_text(c, static_cast<const float*>(f->at(c)));
    case FieldType::kArch:
    case FieldType::kSpace: break;
  }
  return "";
}

bool param_in_file(const TrainerConfig& config, const nasdqn::ConfigField& field) {
  switch (field.in_file) {
    case nasdqn::FieldInFile::kAlways: return true;
    case nasdqn::FieldInFile::kNever: return false;
    case nasdqn::FieldInFile::kIfNotDefault: return get_param(config, field.name) != get_param(TrainerConfig{}, field.name);
    case nasdqn::FieldInFile::kIfPlant: return (field.plants >> static_cast<unsigned>(config.plant.kind) & 1u) != 0;
  }
  return true;
}

std::string params_json_members(const TrainerConfig& config, const std::string& indent) {
  std::string out;
  for (const ConfigField* f : settable_fields()) {
    if (!param_in_file(config, *f)) continue;
    const std::string v = get_param(config, f->name);
    if (!out.empty()) out += ",\n";
    out += indent + "\"" + f->name + "\": " + (is_text(f->type) ? "\"" + v + "\"" : v);
  }
  return out;
}

bool parse_arch_name(const std::string& s, nasdqn::ArchConfig* out) {
  const std::size_t x = s.find('x');
  const std::size_t dash = s.find('-');
  if (x == std::string::npos || dash == std::string::npos || dash < x) return false;
  std::uint32_t layers = 0, units = 0;
  Activation a;
  if (!parse_u32(s.substr(0, x), &layers) || !parse_u32(s.substr(x + 1, dash - x - 1), &units) ||
      !parse_activation(s.substr(dash + 1), &a) || layers < 1 || layers > nasdqn::kMaxHiddenLayers || units < 1 ||
      units > nasdqn::kMaxUnits) {
    return false;
  }
  *out = nasdqn::ArchConfig{static_cast<std::uint16_t>(layers), static_cast<std::uint16_t>(units), a};
  return true;
}

bool parse_activation(const std::string& s, Activation* out) {
  if (s == "relu") { *out = Activation::kRelu; return true; }
  if (s == "tanh") { *out = Activation::kTanh; return true; }
  if (s == "leaky_relu" || s == "lrelu") { *out = Activation::kLeakyRelu; return true; }
  return false;
}

}  // namespace nasdqn_app
