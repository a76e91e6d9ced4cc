// The field table is the only list of configuration fields, so it must hold
// every member of every Config struct exactly once: a member added to a
// struct without its line in lib/src/config_fields.cpp fails here, before it
// could be missing from a checkpoint, from --set or from the C API.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nasdqn/config_fields.h"
#include "nasdqn/nasdqn.h"

using namespace nasdqn;

namespace {

// Converts to any member type: T{Any{}, ..., Any{}} compiles for up to as
// many initialisers as the aggregate T has members.
struct Any {
  template <typename T>
  constexpr operator T() const;  // never defined: unevaluated use only
};

template <typename T, typename Seq, typename = void>
struct Initialisable : std::false_type {};
template <typename T, std::size_t... I>
struct Initialisable<T, std::index_sequence<I...>, decltype(void(T{(void(I), Any{})...}))> : std::true_type {};

// The number of members of the aggregate T (its direct members: a member
// struct counts once).
template <typename T, std::size_t N = 0>
constexpr std::size_t member_count() {
  if constexpr (Initialisable<T, std::make_index_sequence<N + 1>>::value) {
    return member_count<T, N + 1>();
  } else {
    return N;
  }
}

std::size_t member_bytes(FieldType t) {
  switch (t) {
    case FieldType::kF32: return sizeof(float);
    case FieldType::kU32: return sizeof(std::uint32_t);
    case FieldType::kU64: return sizeof(std::uint64_t);
    case FieldType::kBool: return sizeof(bool);
    case FieldType::kEnum: return 1;
    case FieldType::kArch: return sizeof(ArchConfig);
    case FieldType::kSpace:
    case FieldType::kSpaceLayers:
    case FieldType::kSpaceUnits:
    case FieldType::kSpaceActivations: return sizeof(SearchSpace);
    case FieldType::kLadder: return sizeof(ArchLadder);
    case FieldType::kObservationList: return sizeof(float) * kMaxObservationSize;
  }
  return 0;
}

struct Placed {
  const ConfigField* field;
  std::size_t offset;  // of its member in TrainerConfig
};

std::vector<Placed> placed_fields(TrainerConfig& c) {
  std::size_t count = 0;
  const ConfigField* fields = config_fields(&count);
  std::vector<Placed> out;
  for (std::size_t k = 0; k < count; ++k) {
    const auto* at = static_cast<const unsigned char*>(fields[k].at(c));
    out.push_back(Placed{&fields[k], static_cast<std::size_t>(at - reinterpret_cast<const unsigned char*>(&c))});
  }
  return out;
}

template <typename S>
std::size_t part_offset(const TrainerConfig& c, const S& part) {
  return static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&part) -
                                  reinterpret_cast<const unsigned char*>(&c));
}

// Stored fields whose member lies within `part` of c.
template <typename S>
std::size_t fields_within(TrainerConfig& c, const S& part) {
  const std::size_t begin = part_offset(c, part);
  std::size_t n = 0;
  for (const Placed& p : placed_fields(c)) {
    if (p.field->stored && p.offset >= begin && p.offset < begin + sizeof(S)) n += 1;
  }
  return n;
}

}  // namespace

TEST_CASE("config fields: every member of every Config struct is one stored field") {
  TrainerConfig c;
  // A struct's members are its stored fields, one each.
  CHECK(fields_within(c, c.plant.pendulum) == member_count<PendulumConfig>());
  CHECK(fields_within(c, c.plant.cartpole) == member_count<CartPoleConfig>());
  CHECK(fields_within(c, c.plant.mountain_car) == member_count<MountainCarConfig>());
  CHECK(fields_within(c, c.plant.acrobot) == member_count<AcrobotConfig>());
  // Its four per-observation lists are one field each; aggregate
  // initialisation (brace elision) counts each of their elements.
  constexpr std::size_t kExternalMembers = member_count<ExternalPlantConfig>() - 4u * (kMaxObservationSize - 1u);
  CHECK(fields_within(c, c.plant.external) == kExternalMembers);
  CHECK(fields_within(c, c.dqn) == member_count<DqnConfig>());
  CHECK(fields_within(c, c.controller) == member_count<ControllerConfig>());
  CHECK(fields_within(c, c.transfer) == member_count<TransferConfig>());
  CHECK(fields_within(c, c.grow) == member_count<GrowConfig>());
  CHECK(fields_within(c, c.deploy) == member_count<DeployConfig>());
  CHECK(fields_within(c, c.race) == member_count<RaceConfig>());
  CHECK(fields_within(c, c.select) == member_count<SelectConfig>());
  // PlantConfig: its kind and each plant's struct.
  CHECK(fields_within(c, c.plant) ==
        1u + member_count<PendulumConfig>() + member_count<CartPoleConfig>() + member_count<MountainCarConfig>() +
            member_count<AcrobotConfig>() + kExternalMembers);
  CHECK(member_count<PlantConfig>() == 1u + kPlantKindCount);
  // TrainerConfig's own scalars: its members less the nine structs above
  // (plant, dqn, controller, transfer, grow, deploy, race, select) and the
  // fields inside them.
  std::size_t stored = 0;
  for (const Placed& p : placed_fields(c)) stored += p.field->stored ? 1u : 0u;
  const std::size_t in_structs = fields_within(c, c.plant) + fields_within(c, c.dqn) +
                                 fields_within(c, c.controller) + fields_within(c, c.transfer) +
                                 fields_within(c, c.grow) + fields_within(c, c.deploy) + fields_within(c, c.race) +
                                 fields_within(c, c.select);
  CHECK(stored - in_structs == member_count<TrainerConfig>() - 8u);
}

TEST_CASE("config fields: members lie inside the configuration and never overlap") {
  TrainerConfig c;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (const Placed& p : placed_fields(c)) {
    CAPTURE(p.field->name);
    const std::size_t bytes = member_bytes(p.field->type);
    CHECK(p.offset + bytes <= sizeof(TrainerConfig));
    if (!p.field->stored) {
      // A view: of the search space, which a stored field holds.
      CHECK(p.field->at(c) == static_cast<void*>(&c.space));
      continue;
    }
    for (const auto& r : ranges) CHECK((p.offset + bytes <= r.first || r.first + r.second <= p.offset));
    ranges.emplace_back(p.offset, bytes);
  }
}

TEST_CASE("config fields: names are unique and found; enums name every value; C members are distinct") {
  std::size_t count = 0;
  const ConfigField* fields = config_fields(&count);
  REQUIRE(count > 0u);
  std::set<std::string> names;
  std::set<std::int16_t> offsets;
  for (std::size_t k = 0; k < count; ++k) {
    const ConfigField& f = fields[k];
    CAPTURE(f.name);
    CHECK(names.insert(f.name).second);
    CHECK(config_field_find(f.name) == &f);
    CHECK(std::string(f.help).find("default") == std::string::npos);  // readers take it from TrainerConfig{}
    if (f.type == FieldType::kEnum && f.settable) {
      REQUIRE((f.enum_name != nullptr));
      CHECK(f.enum_count >= 2u);
      std::set<std::string> words;
      for (std::uint8_t v = 0; v < f.enum_count; ++v) words.insert(f.enum_name(v));
      CHECK(words.size() == f.enum_count);
    }
    if (!f.settable) CHECK(f.in_file == FieldInFile::kNever);
    if (f.in_file == FieldInFile::kIfPlant) CHECK(f.plants != 0u);
    if (f.c_offset >= 0) {
      CHECK(offsets.insert(f.c_offset).second);
      CHECK(static_cast<std::size_t>(f.c_offset) + 4u <= sizeof(nasdqn_trainer_config));
      CHECK(f.c_offset % 4 == 0);
      CHECK(f.type != FieldType::kArch);
    }
  }
  CHECK(config_field_find("dqn.gammma") == nullptr);
  CHECK(config_field_find("") == nullptr);
  CHECK(config_field_find(nullptr) == nullptr);
}

TEST_CASE("config fields: the agents and plants a field belongs to") {
  const ConfigField* ladder = config_field_find("grow.ladder");
  REQUIRE(ladder != nullptr);
  CHECK(config_field_used_by(*ladder, AgentKind::kGrow));
  CHECK_FALSE(config_field_used_by(*ladder, AgentKind::kRace));
  const ConfigField* deploy = config_field_find("deploy.best_evaluated");
  REQUIRE(deploy != nullptr);
  CHECK(config_field_used_by(*deploy, AgentKind::kGrow));
  CHECK(config_field_used_by(*deploy, AgentKind::kRace));
  CHECK_FALSE(config_field_used_by(*deploy, AgentKind::kNasDqn));
  const ConfigField* gamma = config_field_find("dqn.gamma");
  REQUIRE(gamma != nullptr);
  for (int a = 0; a < kAgentKindCount; ++a) CHECK(config_field_used_by(*gamma, static_cast<AgentKind>(a)));
  // A plant's parameters are its own.
  TrainerConfig c;
  for (const Placed& p : placed_fields(c)) {
    CAPTURE(p.field->name);
    const std::size_t pb = part_offset(c, c.plant.pendulum);
    const std::size_t cb = part_offset(c, c.plant.cartpole);
    const std::size_t mb = part_offset(c, c.plant.mountain_car);
    const std::size_t ab = part_offset(c, c.plant.acrobot);
    const bool in_pendulum = p.offset >= pb && p.offset < pb + sizeof(PendulumConfig);
    const bool in_cartpole = p.offset >= cb && p.offset < cb + sizeof(CartPoleConfig);
    CHECK((p.field->plants == 1u << static_cast<unsigned>(PlantKind::kPendulum)) == in_pendulum);
    CHECK((p.field->plants == 1u << static_cast<unsigned>(PlantKind::kCartPole)) == in_cartpole);
    const bool in_mountain_car = p.offset >= mb && p.offset < mb + sizeof(MountainCarConfig);
    CHECK((p.field->plants == 1u << static_cast<unsigned>(PlantKind::kMountainCar)) == in_mountain_car);
    const bool in_acrobot = p.offset >= ab && p.offset < ab + sizeof(AcrobotConfig);
    CHECK((p.field->plants == 1u << static_cast<unsigned>(PlantKind::kAcrobot)) == in_acrobot);
    const std::size_t eb = part_offset(c, c.plant.external);
    const bool in_external = p.offset >= eb && p.offset < eb + sizeof(ExternalPlantConfig);
    CHECK((p.field->plants == 1u << static_cast<unsigned>(PlantKind::kExternal)) == in_external);
  }
}
