// The two CSVs of a run (run_files.h) parsed from their text: read up to
// the first row that is not exactly what the run loop writes, never past it
// (run_reader.h says why).
#include <climits>
#include <cmath>

#include "nasdqn/arch.h"
#include "report/run_reader.h"
#include "report/text_fields.h"

namespace nasdqn_app {
namespace {

int column(const std::vector<std::string>& header, const char* name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::string& field(const std::vector<std::string>& row, int index) {
  static const std::string kEmpty;
  return index < 0 ? kEmpty : row[static_cast<std::size_t>(index)];
}

bool in_range(const std::string& text, unsigned long long lo, unsigned long long hi) {
  unsigned long long v = 0;
  return parse_whole_text(text, hi, &v) && v >= lo;
}

// "3x64-relu" as nasdqn::arch_name writes it, within the library's bounds.
bool is_arch_name(const std::string& name) {
  const std::size_t x = name.find('x');
  const std::size_t dash = name.find('-');
  if (x == std::string::npos || dash == std::string::npos || dash < x) return false;
  const std::string act = name.substr(dash + 1);
  return in_range(name.substr(0, x), 1, nasdqn::kMaxHiddenLayers) &&
         in_range(name.substr(x + 1, dash - x - 1), 1, nasdqn::kMaxUnits) &&
         (act == "relu" || act == "tanh" || act == "lrelu");
}

// The first complete line is the header. false (with the warnings) when
// there is none.
bool read_header(const TextLines& t, const std::string& file_name, const char* what,
                 std::vector<std::string>* header, std::vector<std::string>* warnings) {
  if (!t.lines.empty()) {
    *header = split_fields(t.lines[0], ',');
    return true;
  }
  if (t.torn.empty()) {
    warnings->push_back(file_name + ": empty file; " + what + " ignored");
  } else {
    warnings->push_back(file_name + " line 1: incomplete last line (no newline); ignored");
    warnings->push_back(file_name + ": no complete header line; " + what + " ignored");
  }
  return false;
}

// Rows 2.. through `read_row` (returns "" or what is wrong with the row),
// stopping at the first bad one; then the torn tail, if any.
template <class ReadRow>
void read_rows(const TextLines& t, const std::string& file_name, std::vector<std::string>* warnings,
               ReadRow read_row) {
  for (std::size_t i = 1; i < t.lines.size(); ++i) {
    if (t.lines[i].empty()) continue;
    const std::string problem = read_row(split_fields(t.lines[i], ','));
    if (problem.empty()) continue;
    std::size_t later = t.torn.empty() ? 0 : 1;
    for (std::size_t j = i + 1; j < t.lines.size(); ++j) later += t.lines[j].empty() ? 0 : 1;
    warnings->push_back(file_name + " line " + std::to_string(i + 1) + ": " + problem + "; stopped here: " +
                        (later == 0 ? std::string("this line ignored")
                                    : "this and " + count_of(later, "later line", "later lines") + " ignored"));
    return;
  }
  if (!t.torn.empty()) {
    warnings->push_back(file_name + " line " + std::to_string(t.lines.size() + 1) +
                        ": incomplete last line (no newline); ignored");
  }
}

std::string field_count_problem(const std::vector<std::string>& row, const std::vector<std::string>& header) {
  if (row.size() == header.size()) return "";
  return "expected " + std::to_string(header.size()) + " fields, found " + std::to_string(row.size());
}

}  // namespace

std::string run_arch_name(const std::string& layers, const std::string& units,
                          const std::string& activation) {
  const std::string act = activation == "leaky_relu" ? std::string("lrelu") : activation;
  return layers + "x" + units + "-" + act;
}

void parse_episodes_text(const std::string& text, const std::string& file_name, RunData* run) {
  const TextLines t = split_lines(text);
  std::vector<std::string> header;
  if (!read_header(t, file_name, "episodes", &header, &run->warnings)) return;
  const int c_episode = column(header, "episode");
  const int c_return = column(header, "return");
  for (const auto& required : {std::make_pair(c_episode, "episode"), std::make_pair(c_return, "return")}) {
    if (required.first < 0) {
      run->warnings.push_back(file_name + ": no '" + required.second + "' column in the header; episodes ignored");
      return;
    }
  }
  run->has_episodes = true;
  const int c_layers = column(header, "layers");
  const int c_units = column(header, "units");
  const int c_activation = column(header, "activation");
  std::size_t non_finite = 0;
  read_rows(t, file_name, &run->warnings, [&](const std::vector<std::string>& row) -> std::string {
    if (std::string p = field_count_problem(row, header); !p.empty()) return p;
    const std::string expected = std::to_string(run->returns.size() + 1);
    if (field(row, c_episode) != expected) {
      return "episode is " + quoted_field(field(row, c_episode)) + ", expected " + expected;
    }
    double ret = 0.0;
    if (!parse_number_text(field(row, c_return), &ret)) {
      return "return " + quoted_field(field(row, c_return)) + " is not a number";
    }
    if (c_layers >= 0 && !in_range(field(row, c_layers), 1, nasdqn::kMaxHiddenLayers)) {
      return "layers " + quoted_field(field(row, c_layers)) + " is not 1.." + std::to_string(nasdqn::kMaxHiddenLayers);
    }
    if (c_units >= 0 && !in_range(field(row, c_units), 1, nasdqn::kMaxUnits)) {
      return "units " + quoted_field(field(row, c_units)) + " is not 1.." + std::to_string(nasdqn::kMaxUnits);
    }
    const std::string& act = field(row, c_activation);
    if (c_activation >= 0 && act != "relu" && act != "tanh" && act != "leaky_relu") {
      return "activation " + quoted_field(act) + " is not relu, tanh or leaky_relu";
    }
    if (!std::isfinite(ret)) ++non_finite;
    run->returns.push_back(ret);
    run->arch.push_back(c_layers < 0 || c_units < 0 || c_activation < 0
                            ? std::string()
                            : run_arch_name(field(row, c_layers), field(row, c_units), act));
    return "";
  });
  if (non_finite > 0) {
    run->warnings.push_back(file_name + ": " + std::to_string(non_finite) +
                            " non-finite returns (nan/inf); metrics over them are empty");
  }
}

namespace {

struct DecisionColumns {
  int update, episode, previous, chosen, explored, switched, mode, exact, steps, refused;
  int drift_max, rel, agree, rel_after, agree_after;
  int race_check, candidates, candidate_evals;
  explicit DecisionColumns(const std::vector<std::string>& h)
      : update(column(h, "update")), episode(column(h, "episode")), previous(column(h, "previous")),
        chosen(column(h, "chosen")), explored(column(h, "explored")), switched(column(h, "switched")),
        mode(column(h, "transfer_mode")), exact(column(h, "transfer_exact")), steps(column(h, "distill_steps")),
        refused(column(h, "refused")), drift_max(column(h, "q_drift_max")), rel(column(h, "q_drift_rel_rmse")),
        agree(column(h, "greedy_agreement")), rel_after(column(h, "q_drift_rel_rmse_after")),
        agree_after(column(h, "greedy_agreement_after")), race_check(column(h, "race_check")),
        candidates(column(h, "candidates")), candidate_evals(column(h, "candidate_evals")) {}
};

// The race columns of a race_check row: as many candidates as evaluation
// means, each candidate a network name, each mean a number (NaN passes:
// a diverged candidate evaluates so), and the winner among them.
std::string read_race_columns(const std::vector<std::string>& row, const DecisionColumns& c, DecisionRow* d) {
  if (c.race_check < 0) return "";
  const std::string& flag = field(row, c.race_check);
  if (flag != "0" && flag != "1") return "race_check " + quoted_field(flag) + " is not 0 or 1";
  d->race_check = flag == "1";
  if (!d->race_check || c.candidates < 0 || c.candidate_evals < 0) return "";
  d->candidates = split_fields(field(row, c.candidates), ';');
  const std::vector<std::string> evals = split_fields(field(row, c.candidate_evals), ';');
  if (evals.size() != d->candidates.size()) {
    return "candidates and candidate_evals list " + std::to_string(d->candidates.size()) + " and " +
           std::to_string(evals.size()) + " items";
  }
  for (std::size_t k = 0; k < evals.size(); ++k) {
    if (!is_arch_name(d->candidates[k])) {
      return "candidate " + quoted_field(d->candidates[k]) + " is not an architecture name (such as 3x64-relu)";
    }
    double v = 0.0;
    if (!parse_number_text(evals[k], &v)) return "candidate_evals " + quoted_field(evals[k]) + " is not a number";
    d->candidate_evals.push_back(v);
  }
  for (const std::string& name : d->candidates) {
    if (name == d->chosen) return "";
  }
  return "chosen " + quoted_field(d->chosen) + " is not among the candidates";
}

// One decisions row into *d, or what is wrong with it. `before` is the row
// read just before it (null for the first).
std::string read_decision(const std::vector<std::string>& row, const DecisionColumns& c, const DecisionRow* before,
                          DecisionRow* d) {
  const std::string expected = std::to_string(before == nullptr ? 1u : before->update + 1u);
  if (field(row, c.update) != expected) {
    return "update is " + quoted_field(field(row, c.update)) + ", expected " + expected;
  }
  d->update = before == nullptr ? 1u : before->update + 1u;
  unsigned long long episode = 0;
  if (!parse_whole_text(field(row, c.episode), UINT_MAX, &episode) || episode == 0) {
    return "episode " + quoted_field(field(row, c.episode)) + " is not an episode number (1, 2, ...)";
  }
  if (before != nullptr && episode <= before->episode) {
    return "episode " + std::to_string(episode) + " is not after episode " + std::to_string(before->episode) +
           " of update " + std::to_string(before->update);
  }
  d->episode = static_cast<unsigned>(episode);
  for (const auto& arch : {std::make_pair(c.previous, "previous"), std::make_pair(c.chosen, "chosen")}) {
    if (arch.first >= 0 && !is_arch_name(field(row, arch.first))) {
      return std::string(arch.second) + " " + quoted_field(field(row, arch.first)) +
             " is not an architecture name (such as 3x64-relu)";
    }
  }
  d->previous = field(row, c.previous);
  d->chosen = field(row, c.chosen);
  const std::pair<int, bool*> flags[] = {{c.explored, &d->explored}, {c.switched, &d->switched},
                                         {c.exact, &d->transfer_exact}, {c.refused, &d->refused}};
  const char* const flag_names[] = {"explored", "switched", "transfer_exact", "refused"};
  for (std::size_t k = 0; k < 4; ++k) {
    if (flags[k].first < 0) continue;
    const std::string& v = field(row, flags[k].first);
    if (v != "0" && v != "1") return std::string(flag_names[k]) + " " + quoted_field(v) + " is not 0 or 1";
    *flags[k].second = v == "1";
  }
  if (c.mode >= 0) {
    d->transfer_mode = field(row, c.mode);
    const std::string& m = d->transfer_mode;
    if (m != "overlap" && m != "preserve" && m != "distill" && m != "preserve+distill") {
      return "transfer_mode " + quoted_field(m) + " is not overlap, preserve, distill or preserve+distill";
    }
  }
  unsigned long long steps = 0;
  if (c.steps >= 0 && !parse_whole_text(field(row, c.steps), UINT_MAX, &steps)) {
    return "distill_steps " + quoted_field(field(row, c.steps)) + " is not a whole number";
  }
  d->distill_steps = static_cast<unsigned>(steps);
  // Drifts are >= 0 and agreements fractions; NaN is what a diverged
  // network's transfer measures, so it passes.
  struct Number { int column; const char* name; double* out; double hi; };
  const Number numbers[] = {{c.drift_max, "q_drift_max", &d->q_drift_max, HUGE_VAL},
                            {c.rel, "q_drift_rel_rmse", &d->q_drift_rel_rmse, HUGE_VAL},
                            {c.agree, "greedy_agreement", &d->greedy_agreement, 1.0},
                            {c.rel_after, "q_drift_rel_rmse_after", &d->q_drift_rel_rmse_after, HUGE_VAL},
                            {c.agree_after, "greedy_agreement_after", &d->greedy_agreement_after, 1.0}};
  for (const Number& n : numbers) {
    if (n.column < 0) continue;
    const std::string& v = field(row, n.column);
    if (!parse_number_text(v, n.out)) return std::string(n.name) + " " + quoted_field(v) + " is not a number";
    if (*n.out < 0.0 || *n.out > n.hi) return std::string(n.name) + " " + quoted_field(v) + " is out of range";
  }
  if (std::string p = read_race_columns(row, c, d); !p.empty()) return p;
  if (d->switched && d->refused) return "switched and refused are both 1";
  if (c.previous >= 0 && c.chosen >= 0 && d->switched && d->chosen == d->previous) {
    return "switched is 1 but chosen is previous (" + quoted_field(d->chosen) + ")";
  }
  if (before != nullptr && c.previous >= 0 && c.chosen >= 0) {
    const std::string& left = before->switched ? before->chosen : before->previous;
    if (d->previous != left) {
      return "previous " + quoted_field(d->previous) + " is not the network update " + std::to_string(before->update) +
             " left (" + quoted_field(left) + ")";
    }
  }
  return "";
}

}  // namespace

void parse_decisions_text(const std::string& text, const std::string& file_name, RunData* run) {
  const TextLines t = split_lines(text);
  std::vector<std::string> header;
  if (!read_header(t, file_name, "decisions", &header, &run->warnings)) return;
  const DecisionColumns c(header);
  for (const auto& required : {std::make_pair(c.update, "update"), std::make_pair(c.episode, "episode")}) {
    if (required.first < 0) {
      run->warnings.push_back(file_name + ": no '" + required.second + "' column in the header; decisions ignored");
      return;
    }
  }
  run->has_decisions = true;
  read_rows(t, file_name, &run->warnings, [&](const std::vector<std::string>& row) -> std::string {
    if (std::string p = field_count_problem(row, header); !p.empty()) return p;
    DecisionRow d;
    const std::string problem = read_decision(row, c, run->decisions.empty() ? nullptr : &run->decisions.back(), &d);
    if (problem.empty()) run->decisions.push_back(std::move(d));
    return problem;
  });
}

}  // namespace nasdqn_app
