#include "run_dir_target.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include "report/json_mini.h"
#include "report/report_contents.h"
#include "report/report_figures.h"
#include "report/report_html.h"
#include "report/report_json.h"
#include "report/report_tables.h"
#include "report/run_reader.h"
#include "report/study_contents.h"
#include "report/study_report.h"
#include "report/summary_parse.h"
#include "report/yardstick.h"
#include "run/switch_summary.h"

namespace nasdqn_fuzz {
namespace {

using Params = std::vector<std::pair<std::string, std::string>>;

// The fixture's run, whose run.json names it.
const char* const kAgent = "nas-fp";
constexpr unsigned kSeed = 1;

struct Parsed {
  nasdqn_app::RunData run;
  Params params;
  std::vector<std::string> config_warnings;
};

Parsed parse_parts(const std::string& input) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() < 3) {
    const std::size_t at = input.find(kRunDirSeparator, start);
    if (at == std::string::npos) break;
    parts.push_back(input.substr(start, at - start));
    start = at + 1;
  }
  parts.push_back(input.substr(start));
  Parsed p;
  p.run.agent = kAgent;
  p.run.seed = kSeed;
  nasdqn_app::parse_episodes_text(parts[0], "nas-fp-seed1.csv", &p.run);
  if (parts.size() > 1) nasdqn_app::parse_decisions_text(parts[1], "nas-fp-seed1-decisions.csv", &p.run);
  if (parts.size() > 2) nasdqn_app::parse_run_json_text(parts[2], "nas-fp-seed1-run.json", &p.run);
  nasdqn_app::check_run_consistency(&p.run);
  std::string error;
  if (parts.size() > 3 &&
      !nasdqn_app::parse_config_text(parts[3], "config.json", &p.params, &p.config_warnings, &error)) {
    if (error.empty() || !p.params.empty()) std::abort();  // a refusal says why and gives nothing
  }
  return p;
}

// What run_reader.h promises about whatever it accepted.
void check_promises(const nasdqn_app::RunData& run) {
  if (run.returns.size() != run.arch.size()) std::abort();
  if (!run.has_episodes && !run.returns.empty()) std::abort();
  if (!run.has_decisions && !run.decisions.empty()) std::abort();
  for (std::size_t k = 0; k < run.decisions.size(); ++k) {
    const nasdqn_app::DecisionRow& d = run.decisions[k];
    if (d.update != k + 1 || d.episode == 0) std::abort();
    if (k > 0 && d.episode <= run.decisions[k - 1].episode) std::abort();
    if (d.switched && d.refused) std::abort();
  }
  const nasdqn_app::RunSummaryFile& s = run.summary;
  for (const double count : {s.episodes_planned, s.episodes_done, s.switches}) {
    if (!std::isnan(count) && (count < 0.0 || count != std::floor(count))) std::abort();
  }
  for (const double seconds : {s.train_seconds, s.switch_seconds, s.greedy_std}) {
    if (!std::isnan(seconds) && !(seconds >= 0.0 && std::isfinite(seconds))) std::abort();
  }
  for (const std::string& w : run.warnings) {
    if (w.empty()) std::abort();
  }
}

// Small windows and few resamples: a fuzz input has tens of episodes, not
// thousands, and every metric should have data to work on.
nasdqn_app::ReportOptions fuzz_options() {
  nasdqn_app::ReportOptions o;
  o.metrics.final_window = 10;
  o.metrics.rolling_window = 5;
  o.metrics.threshold = 30.0;
  o.metrics.switch_cost.window = 3;
  o.bootstrap.resamples = 40;
  return o;
}

// Equal doubles, bit for bit when finite; JSON has no NaN or infinity, so
// the writer's null reads back as NaN for either.
bool same(double written, double read) { return (!std::isfinite(written) && std::isnan(read)) || written == read; }

bool same_metrics(const std::vector<nasdqn_app::RunMetrics>& a, const std::vector<nasdqn_app::RunMetrics>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const nasdqn_app::RunMetrics& x = a[k];
    const nasdqn_app::RunMetrics& y = b[k];
    if (x.agent != y.agent || x.seed != y.seed || x.episodes != y.episodes || x.final_count != y.final_count ||
        !same(x.final_mean, y.final_mean) || !same(x.final_std, y.final_std) || !same(x.peak, y.peak) ||
        x.episodes_to_threshold != y.episodes_to_threshold || !same(x.train_seconds, y.train_seconds) ||
        !same(x.switch_seconds, y.switch_seconds) || x.updates != y.updates || x.switches != y.switches ||
        !same(x.greedy_mean, y.greedy_mean) || !same(x.greedy_std, y.greedy_std) ||
        x.has_switch_cost != y.has_switch_cost) {
      return false;
    }
    const nasdqn_app::RunSwitchCost& c = x.switch_cost;
    const nasdqn_app::RunSwitchCost& d = y.switch_cost;
    if (c.switches.size() != d.switches.size() || c.excluded != d.excluded || !same(c.mean_dip, d.mean_dip) ||
        !same(c.ratio, d.ratio) || !same(c.median_recovery, d.median_recovery) ||
        c.never_recovered != d.never_recovered) {
      return false;
    }
    for (std::size_t i = 0; i < c.switches.size(); ++i) {
      const nasdqn_app::SwitchCost& s = c.switches[i];
      const nasdqn_app::SwitchCost& t = d.switches[i];
      if (s.episode != t.episode || !same(s.before, t.before) || !same(s.after, t.after) || !same(s.dip, t.dip) ||
          !same(s.ratio, t.ratio) || s.recovery != t.recovery) {
        return false;
      }
    }
  }
  return true;
}

std::string read_whole(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  *ok = *ok && static_cast<bool>(in);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_seed(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string join(const std::vector<std::string>& files) {
  std::string out;
  for (std::size_t k = 0; k < files.size(); ++k) out += (k > 0 ? std::string(1, kRunDirSeparator) : "") + files[k];
  return out;
}

}  // namespace

void run_dir_one(const std::uint8_t* data, std::size_t size) {
  Parsed p = parse_parts(std::string(reinterpret_cast<const char*>(data), size));
  check_promises(p.run);
  const std::string switches = nasdqn_app::switch_summary_text(p.run);
  if (p.run.has_decisions != !switches.empty()) std::abort();

  nasdqn_app::RunData second = p.run;
  second.seed = kSeed + 1;
  nasdqn_app::RunData fixed = p.run;
  fixed.agent = "small";
  std::vector<nasdqn_app::RunData> runs = {std::move(p.run), std::move(second), std::move(fixed)};
  nasdqn_app::ReportContents report = nasdqn_app::assemble_report(std::move(runs), std::move(p.params), fuzz_options());
  report.warnings.insert(report.warnings.begin(), p.config_warnings.begin(), p.config_warnings.end());
  (void)nasdqn_app::summary_csv(report);
  (void)nasdqn_app::summary_markdown(report);
  // summary.json is valid JSON always (report_json.h): whatever the runs hold.
  nasdqn_app::JsonValue v;
  std::string error;
  const std::string json = nasdqn_app::summary_json(report);
  if (!nasdqn_app::parse_json(json, &v, &error)) std::abort();
  // ... and reads back as the very metrics it was written from.
  nasdqn_app::SummaryRuns back;
  if (!nasdqn_app::parse_summary_runs(json, &back, &error)) std::abort();
  if (!same_metrics(back.runs, report.run_metrics)) std::abort();
  const std::vector<nasdqn_app::Figure> figures = nasdqn_app::build_figures(report);
  (void)nasdqn_app::report_html(report, figures);

  // The study's writers over the same runs, with the balance yardstick
  // given rather than solved (a DP solve per input would take seconds).
  (void)nasdqn_app::is_paper_pendulum(report.params);
  nasdqn_app::Yardstick yardstick;
  yardstick.optimal = 199.93;
  yardstick.zero_torque = 133.92;
  yardstick.random_action = 87.87;
  yardstick.known = true;
  nasdqn_app::StudyContents study;
  study.scenarios.push_back(nasdqn_app::scenario_result_of("fuzz", report, yardstick));
  study.scenarios.push_back(nasdqn_app::scenario_result_of(
      "from-summary", nasdqn_app::report_from_metrics(back.runs, report.params, report.options), yardstick));
  const std::vector<std::string> profiles = {nasdqn_app::performance_profile_svg(study.scenarios[0])};
  (void)nasdqn_app::study_markdown(study);
  (void)nasdqn_app::study_csv(study);
  (void)nasdqn_app::study_html(study, profiles);
}

bool write_run_dir_seeds(const std::string& out_dir, const std::string& fixture_dir, int* count) {
  bool ok = true;
  const std::vector<std::string> files = {read_whole(fixture_dir + "/runs/nas-fp-seed1.csv", &ok),
                                          read_whole(fixture_dir + "/runs/nas-fp-seed1-decisions.csv", &ok),
                                          read_whole(fixture_dir + "/runs/nas-fp-seed1-run.json", &ok),
                                          read_whole(fixture_dir + "/config.json", &ok)};
  if (!ok) return false;
  // The fixture must still be a clean run of today's formats, or the seeds
  // would start the fuzzer off in the error paths only.
  const std::string whole = join(files);
  Parsed clean = parse_parts(whole);
  if (!clean.run.warnings.empty() || !clean.config_warnings.empty() || clean.params.empty()) return false;

  std::vector<std::pair<std::string, std::string>> seeds = {
      {"whole", whole},
      {"episodes-only", files[0]},
      {"csvs-only", join({files[0], files[1]})},
      {"no-csvs", join({"", "", files[2], files[3]})},
  };
  // Each file torn in the middle of a line, the others whole.
  const char* const names[] = {"torn-episodes", "torn-decisions", "torn-run-json", "torn-config"};
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::vector<std::string> torn = files;
    torn[k] = torn[k].substr(0, torn[k].size() / 2);
    seeds.emplace_back(names[k], join(torn));
  }
  std::string crlf;
  for (const char c : whole) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  seeds.emplace_back("crlf", crlf);
  for (const auto& s : seeds) write_seed(out_dir + "/seed-" + s.first, s.second);
  *count = static_cast<int>(seeds.size());
  return true;
}

}  // namespace nasdqn_fuzz
