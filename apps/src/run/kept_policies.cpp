#include "run/kept_policies.h"

#include "common/param_table.h"
#include "common/text_parse.h"
#include "host/host.h"
#include "nasdqn/deploy.h"
#include "nasdqn/grow.h"
#include "report/json_mini.h"
#include "common/run_files.h"

namespace nasdqn_app {
namespace {

std::vector<std::string> split_semicolons(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t at = text.find(';', from);
    out.push_back(text.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) break;
    from = at + 1;
  }
  return out;
}

bool string_member(const JsonValue& v, const char* key, std::string* out) {
  const JsonValue* m = json_member(v, key);
  if (m == nullptr || m->kind != JsonKind::kString) return false;
  *out = m->text;
  return true;
}

}  // namespace

bool read_kept_policies(const std::string& dir, const std::string& stem, KeptPolicies* out, std::string* error) {
  const std::string path = run_json_path(dir, stem);
  std::string text;
  if (nasdqn_host::read_file(path, &text, error) != nasdqn_host::ReadResult::kRead) {
    *error = path + ": cannot read (has the run finished?)";
    return false;
  }
  JsonValue v;
  std::string parse_error;
  if (!parse_json(text, &v, &parse_error)) {
    *error = path + ": " + parse_error;
    return false;
  }
  std::string archs, evals;
  double random = 0;
  if (!string_member(v, "kept_archs", &archs) || !string_member(v, "kept_train_evals", &evals) ||
      !json_member_number(v, "grow_random_return", &random)) {
    *error = stem + " kept no networks to choose from (only finished grow and race runs do)";
    return false;
  }
  const std::vector<std::string> a = split_semicolons(archs), e = split_semicolons(evals);
  KeptPolicies k;
  k.random_return = static_cast<float>(random);
  for (std::size_t i = 0; i < a.size(); ++i) {
    nasdqn::ArchConfig arch;
    float eval = 0;
    if (a.size() != e.size() || !parse_arch_name(a[i], &arch) || !parse_f32(e[i], &eval)) {
      *error = path + ": kept_archs and kept_train_evals are malformed";
      return false;
    }
    k.archs.push_back(arch);
    k.train_evals.push_back(eval);
  }
  *out = k;
  return true;
}

int pick_smallest_within(const KeptPolicies& kept, float x_percent) {
  nasdqn::DeployConfig d;
  d.smallest_within = x_percent;
  // Every listed network exists: run.json lists only the kept ones, at
  // most one per rung.
  bool present[nasdqn::kMaxLadderRungs] = {};
  const std::size_t n = kept.archs.size() < nasdqn::kMaxLadderRungs ? kept.archs.size() : nasdqn::kMaxLadderRungs;
  for (std::size_t k = 0; k < n; ++k) present[k] = true;
  return nasdqn::deploy_pick(d, kept.train_evals.data(), present, static_cast<int>(n), kept.random_return);
}

}  // namespace nasdqn_app
