// build_report end to end on a tiny synthetic run directory, plus the claim
// rules on crafted summaries.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "json_mini.h"
#include "report.h"
#include "report_agents.h"
#include "report_claims.h"
#include "report_figures.h"
#include "report_model.h"
#include "run_files.h"
#include "run_reader.h"
#include "svg_axes.h"
#include "svg_plot.h"

using namespace nasdqn_app;
namespace fs = std::filesystem;

namespace {

// --- files -----------------------------------------------------------------

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(NASDQN_TEST_TMP) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  return dir;
}

struct Episode {
  double ret;
  int layers;
  int units;
  const char* activation;
};

void write_episodes(const fs::path& dir, const std::string& agent, unsigned seed, const std::vector<Episode>& eps,
                    const std::string& torn_tail = "") {
  std::string text = std::string(kEpisodeCsvHeader) + "\n";
  char line[256];
  for (std::size_t i = 0; i < eps.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu,%.9g,%d,%d,%s,%.9g,%d,%.3f\n", i + 1, eps[i].ret, eps[i].layers,
                  eps[i].units, eps[i].activation, 0.5, 200, 1.25);
    text += line;
  }
  write_text(episodes_csv_path(dir.string(), run_stem(agent, seed)), text + torn_tail);
}

void write_decision(const fs::path& dir, const std::string& agent, unsigned seed, unsigned episode,
                    const std::string& previous, const std::string& chosen) {
  std::string row = "1," + std::to_string(episode) + "," + previous + ",81,1,1,0.5,1,0.3," + previous + ",81,0,1," +
                    chosen + "," + (previous == chosen ? "0" : "1") + ",0.95,0.1,0.05,12000,3000";
  // Columns the format gains after these twenty (transfer mode, drift after
  // distillation, ...) are filled with 0, so the row always matches the
  // header the run loop writes.
  const std::string header = kDecisionCsvHeader;
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (auto n = commas(row); n < commas(header); ++n) row += ",0";
  write_text(decisions_csv_path(dir.string(), run_stem(agent, seed)), header + "\n" + row + "\n");
}

// `greedy` > 0 adds the final policy's greedy evaluation (mean, std 2.5).
void write_run_json(const fs::path& dir, const std::string& agent, unsigned seed, double train, double sw,
                    double greedy = 0.0) {
  char greedy_text[96] = "";
  if (greedy > 0.0) std::snprintf(greedy_text, sizeof greedy_text, ", \"greedy_mean\": %.9g, \"greedy_std\": 2.5", greedy);
  char text[512];
  std::snprintf(text, sizeof text,
                "{\"agent\": \"%s\", \"seed\": %u, \"episodes_planned\": 120, \"episodes_done\": 120, "
                "\"interval\": 60, \"finished\": true, \"train_seconds\": %.9g, \"switch_seconds\": %.9g, "
                "\"switches\": 1, \"total_steps\": 24000, \"total_updates\": 23000%s}\n",
                agent.c_str(), seed, train, sw, greedy_text);
  write_text(run_json_path(dir.string(), run_stem(agent, seed)), text);
}

// Two agents x two seeds x 120 episodes, every metric computable by hand:
//   nas 1:   returns 2e (2..240), 2x32-relu then 3x64-tanh from episode 61
//   nas 2:   200 throughout, 4x128-leaky_relu
//   small 1: 100 throughout
//   small 2: 90/110 alternating, no run.json, a torn last line
fs::path make_fixture(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  std::vector<Episode> nas1, nas2, small1, small2;
  for (int e = 1; e <= 120; ++e) {
    nas1.push_back({2.0 * e, e <= 60 ? 2 : 3, e <= 60 ? 32 : 64, e <= 60 ? "relu" : "tanh"});
    nas2.push_back({200.0, 4, 128, "leaky_relu"});
    small1.push_back({100.0, 2, 32, "relu"});
    small2.push_back({e % 2 == 1 ? 90.0 : 110.0, 2, 32, "relu"});
  }
  write_episodes(dir, "nas", 1, nas1);
  write_episodes(dir, "nas", 2, nas2);
  write_episodes(dir, "small", 1, small1);
  write_episodes(dir, "small", 2, small2, "121,10");
  write_decision(dir, "nas", 1, 60, "2x32-relu", "3x64-tanh");
  write_decision(dir, "nas", 2, 60, "4x128-lrelu", "4x128-lrelu");
  write_run_json(dir, "nas", 1, 10.5, 0.25, 187.5);
  write_run_json(dir, "nas", 2, 12.0, 0.5);
  write_run_json(dir, "small", 1, 8.0, 0.0);
  write_text(dir / "config.json",
             "{\"dqn.gamma\": 0.99, \"episodes\": 120, \"agents\": \"nas,small\", \"seeds\": \"1,2\", "
             "\"note\": \"<b>&amp\", \"fast\": false}\n");
  return dir;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

// --- a small well-formedness checker ---------------------------------------
// Every opened tag closed in order, attribute values quoted, entities well
// formed, one root. In HTML mode the doctype and void elements are allowed
// and <style> content is raw text.

struct XmlResult {
  bool ok = false;
  std::string error;
  std::string root;
  std::string root_xmlns;
  std::size_t elements = 0;
};

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == ':' || c == '.';
}

bool entity_ok(const std::string& s, std::size_t amp) {
  const std::size_t semi = s.find(';', amp);
  if (semi == std::string::npos || semi == amp + 1 || semi - amp > 10) return false;
  const std::string body = s.substr(amp + 1, semi - amp - 1);
  if (body[0] == '#') {
    if (body.size() < 2) return false;
    const bool hex = body[1] == 'x';
    for (std::size_t i = hex ? 2 : 1; i < body.size(); ++i) {
      if (hex ? std::isxdigit(static_cast<unsigned char>(body[i])) == 0
              : std::isdigit(static_cast<unsigned char>(body[i])) == 0) {
        return false;
      }
    }
    return true;
  }
  for (const char c : body) {
    if (std::isalpha(static_cast<unsigned char>(c)) == 0) return false;
  }
  return true;
}

XmlResult check_markup(const std::string& s, bool html) {
  static const std::set<std::string> kVoid = {"meta", "link", "br", "img", "hr", "input"};
  XmlResult r;
  std::vector<std::string> stack;
  bool root_closed = false;
  auto fail = [&](const std::string& why, std::size_t at) {
    r.error = why + " at offset " + std::to_string(at);
    return r;
  };
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c != '<') {
      if (c == '&' && !entity_ok(s, i)) return fail("bad entity", i);
      if (stack.empty() && std::isspace(static_cast<unsigned char>(c)) == 0) return fail("text outside the root", i);
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i);
      if (end == std::string::npos) return fail("unterminated comment", i);
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<!") == 0) {
      if (!html || !stack.empty()) return fail("unexpected <!", i);
      i = s.find('>', i) + 1;
      continue;
    }
    if (s.compare(i, 2, "</") == 0) {
      const std::size_t end = s.find('>', i);
      if (end == std::string::npos) return fail("unterminated end tag", i);
      const std::string name = s.substr(i + 2, end - i - 2);
      if (stack.empty() || stack.back() != name) {
        return fail("</" + name + "> does not close <" + (stack.empty() ? "" : stack.back()) + ">", i);
      }
      stack.pop_back();
      if (stack.empty()) root_closed = true;
      i = end + 1;
      continue;
    }
    std::size_t p = i + 1;
    while (p < s.size() && is_name_char(s[p])) ++p;
    const std::string name = s.substr(i + 1, p - i - 1);
    if (name.empty()) return fail("empty tag name", i);
    if (stack.empty() && root_closed) return fail("second root element", i);
    const bool is_root = stack.empty() && r.root.empty();
    if (is_root) r.root = name;
    ++r.elements;
    std::set<std::string> seen;
    bool self_closing = false;
    while (true) {
      while (p < s.size() && std::isspace(static_cast<unsigned char>(s[p])) != 0) ++p;
      if (p >= s.size()) return fail("unterminated tag <" + name, i);
      if (s.compare(p, 2, "/>") == 0) {
        self_closing = true;
        p += 2;
        break;
      }
      if (s[p] == '>') {
        ++p;
        break;
      }
      const std::size_t a0 = p;
      while (p < s.size() && is_name_char(s[p])) ++p;
      const std::string attr = s.substr(a0, p - a0);
      if (attr.empty()) return fail("bad attribute in <" + name, p);
      if (!seen.insert(attr).second) return fail("duplicate attribute " + attr, p);
      if (p >= s.size() || s[p] != '=') return fail("attribute " + attr + " without value", p);
      ++p;
      if (p >= s.size() || (s[p] != '"' && s[p] != '\'')) return fail("unquoted attribute " + attr, p);
      const char quote = s[p];
      const std::size_t close = s.find(quote, p + 1);
      if (close == std::string::npos) return fail("unbalanced quote in " + attr, p);
      const std::string value = s.substr(p + 1, close - p - 1);
      if (value.find('<') != std::string::npos) return fail("'<' in attribute " + attr, p);
      for (std::size_t k = 0; k < value.size(); ++k) {
        if (value[k] == '&' && !entity_ok(value, k)) return fail("bad entity in attribute " + attr, p);
      }
      if (is_root && attr == "xmlns") r.root_xmlns = value;
      p = close + 1;
    }
    i = p;
    if (self_closing || (html && kVoid.count(name) > 0)) {
      if (stack.empty()) root_closed = true;
      continue;
    }
    if (html && (name == "style" || name == "script")) {
      const std::size_t end = s.find("</" + name + ">", i);
      if (end == std::string::npos) return fail("unterminated <" + name + ">", i);
      i = end + name.size() + 3;
      continue;
    }
    stack.push_back(name);
  }
  if (!stack.empty()) return fail("<" + stack.back() + "> never closed", s.size());
  if (r.root.empty()) return fail("no root element", 0);
  r.ok = true;
  return r;
}

void check_svg(const std::string& svg, const std::string& what) {
  INFO(what);
  const XmlResult x = check_markup(svg, false);
  INFO(x.error);
  CHECK(x.ok);
  CHECK(x.root == "svg");
  CHECK(x.root_xmlns == "http://www.w3.org/2000/svg");
  CHECK(x.elements > 10);
}

// --- claims on crafted runs --------------------------------------------------

RunMetrics run(const std::string& agent, unsigned seed, double final_mean, double final_std, double ett,
               double train, double sw) {
  RunMetrics m;
  m.agent = agent;
  m.seed = seed;
  m.episodes = 2000;
  m.final_mean = final_mean;
  m.final_std = final_std;
  m.peak = final_mean + 10.0;
  if (ett > 0.0) m.episodes_to_threshold = static_cast<std::size_t>(ett);
  m.train_seconds = train;
  m.switch_seconds = sw;
  return m;
}

// Three seeds per agent; `values` are the per-seed final means.
void add(std::vector<RunMetrics>* runs, const std::string& agent, std::vector<double> means, double stdev,
         double ett, double train, double sw) {
  for (unsigned k = 0; k < means.size(); ++k) runs->push_back(run(agent, k + 1, means[k], stdev + k, ett, train + k, sw));
}

std::vector<RunMetrics> paper_like_runs() {
  std::vector<RunMetrics> r;
  add(&r, "nas", {200, 210, 205}, 5.0, 100, 100.0, 1.0);
  add(&r, "random", {150, 140, 145}, 20.0, 1000, 98.0, 1.0);
  add(&r, "small", {100, 110, 105}, 20.0, 300, 50.0, 0.0);
  add(&r, "medium", {150, 160, 155}, 20.0, 250, 80.0, 0.0);
  add(&r, "large", {50, 60, 55}, 20.0, 0, 99.0, 0.0);  // never reaches the threshold
  return r;
}

const ClaimResult& claim(const std::vector<ClaimResult>& claims, const char* id) {
  for (const ClaimResult& c : claims) {
    if (c.id == id) return c;
  }
  FAIL("no claim " << id);
  return claims.front();
}

std::vector<ClaimResult> judge(const std::vector<RunMetrics>& runs) {
  return judge_claims(summarise_agents(runs, BootstrapConfig{}), ClaimRules{});
}

}  // namespace

TEST_CASE("build_report writes every output with the expected numbers") {
  const fs::path dir = make_fixture("report_basic");
  std::string error;
  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);

  for (const char* f : {"summary.csv", "summary.md", "summary.json", "report.html"}) {
    INFO(f);
    CHECK(fs::is_regular_file(dir / f));
  }
  const std::set<std::string> expected_figures = {
      "learning_curves.svg",    "final_performance.svg",      "episodes_to_threshold.svg",
      "stability.svg",          "compute_cost.svg",           "architecture_frequency.svg", "switch_dip.svg",
      "architecture_over_time_nas-seed1.svg", "architecture_over_time_nas-seed2.svg"};
  std::set<std::string> figures;
  for (const auto& entry : fs::directory_iterator(dir / "figures")) figures.insert(entry.path().filename().string());
  CHECK(figures == expected_figures);

  SUBCASE("summary.csv: header and hand-computed rows") {
    const std::vector<std::string> lines = split(read_text(dir / "summary.csv"), '\n');
    REQUIRE(lines.size() == 6);  // header, 4 runs, final newline
    CHECK(lines[0] ==
          "agent,seed,final_mean,final_std,peak,episodes_to_threshold,train_seconds,switch_seconds,greedy_mean,"
          "switches_counted,switch_dip_mean,switch_ratio,switch_recovery_median,switch_never_recovered");
    CHECK(lines[5].empty());
    const std::vector<std::string> nas1 = split(lines[1], ',');
    REQUIRE(nas1.size() == 14);
    CHECK(nas1[0] == "nas");
    CHECK(nas1[1] == "1");
    CHECK(std::stod(nas1[2]) == doctest::Approx(141.0));  // mean of 2*(21..120)
    CHECK(std::stod(nas1[3]) == doctest::Approx(2.0 * std::sqrt(9999.0 / 12.0)));
    CHECK(nas1[4] == "240");
    CHECK(nas1[5] == "100");  // 2*(51..100) averages 151
    CHECK(nas1[6] == "10.5");
    CHECK(nas1[7] == "0.25");
    CHECK(nas1[8] == "187.5");  // greedy_mean from run.json
    // The switch after episode 60: before = 2*mean(41..60) = 101, after =
    // 2*mean(61..80) = 141; episode 61 alone (122) is already back.
    CHECK(nas1[9] == "1");
    CHECK(std::stod(nas1[10]) == doctest::Approx(40.0));
    CHECK(std::stod(nas1[11]) == doctest::Approx(141.0 / 101.0));
    CHECK(nas1[12] == "1");
    CHECK(nas1[13] == "0");
    // No greedy evaluation recorded: empty; a decisions file without a
    // switch: 0 counted, the rest empty.
    CHECK(lines[2] == "nas,2,200,0,200,50,12,0.5,,0,,,,");
    CHECK(lines[3] == "small,1,100,0,100,,8,0,,,,,,");    // no decisions file: all switch cells empty
    CHECK(lines[4] == "small,2,100,10,110,,,,,,,,,");  // no run.json: times empty
  }

  SUBCASE("summary.json is valid JSON with the per-agent numbers") {
    JsonValue v;
    std::string why;
    REQUIRE_MESSAGE(parse_json(read_text(dir / "summary.json"), &v, &why), why);
    const JsonValue* agents = json_member(v, "agents");
    REQUIRE(agents != nullptr);
    REQUIRE(agents->items.size() == 2);
    const JsonValue& nas = agents->items[0];
    CHECK(json_member(nas, "agent")->text == "nas");
    const JsonValue* fm = json_member(*json_member(nas, "metrics"), "final_mean");
    REQUIRE(fm != nullptr);
    CHECK(json_member(*fm, "mean")->number == doctest::Approx(170.5));
    CHECK(json_member(*fm, "std")->number == doctest::Approx(std::sqrt(2.0) * 29.5));  // sample std of {141, 200}
    const JsonValue* ci = json_member(*fm, "ci95");
    REQUIRE(ci->items.size() == 2);
    CHECK(ci->items[0].number >= 141.0);
    CHECK(ci->items[1].number <= 200.0);
    CHECK(ci->items[0].number <= 170.5);
    CHECK(ci->items[1].number >= 170.5);
    const JsonValue* greedy = json_member(*json_member(nas, "metrics"), "greedy_mean");
    REQUIRE(greedy != nullptr);
    CHECK(json_member(*greedy, "n")->number == 1.0);
    CHECK(json_member(*greedy, "mean")->number == 187.5);
    const JsonValue& run0 = json_member(v, "runs")->items[0];
    CHECK(json_member(run0, "greedy_std")->number == 2.5);
    CHECK(json_member(json_member(v, "runs")->items[1], "greedy_mean")->kind == JsonKind::kNull);
    const JsonValue& small = agents->items[1];
    CHECK(json_member(small, "p_nas_beats")->number == 1.0);
    CHECK(json_member(small, "reached_threshold")->number == 0.0);
    const JsonValue* ett = json_member(*json_member(small, "metrics"), "episodes_to_threshold");
    CHECK(json_member(*ett, "mean")->kind == JsonKind::kNull);  // never reached: null, not NaN
    const JsonValue* claims = json_member(v, "claims");
    REQUIRE(claims->items.size() == 4);
    for (const JsonValue& c : claims->items) CHECK(json_member(c, "verdict")->text == "inconclusive");
    CHECK(json_member(claims->items[0], "qualifier")->text == "agents medium, large not run");
    const JsonValue* warnings = json_member(v, "warnings");
    bool torn = false, no_json = false;
    for (const JsonValue& w : warnings->items) {
      torn = torn || contains(w.text, "small-seed2.csv line 122");
      no_json = no_json || contains(w.text, "small-seed2: no usable run.json");
    }
    CHECK(torn);
    CHECK(no_json);
  }

  SUBCASE("every SVG is well-formed, readable and inlined in report.html") {
    const std::string html = read_text(dir / "report.html");
    for (const std::string& f : expected_figures) {
      const std::string svg = read_text(dir / "figures" / f);
      check_svg(svg, f);
      CHECK(contains(svg, "font-size=\"12\""));
      CHECK_FALSE(contains(svg, "font-size=\"1\""));
      INFO(f);
      CHECK(contains(html, svg));
    }
  }

  SUBCASE("report.html is a well-formed self-contained page with the claims and parameters") {
    const std::string html = read_text(dir / "report.html");
    const XmlResult x = check_markup(html, true);
    INFO(x.error);
    CHECK(x.ok);
    CHECK(x.root == "html");
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK_FALSE(contains(html, "http://www.w3.org/2000/svg\" href"));
    CHECK_FALSE(contains(html, "<script"));
    CHECK_FALSE(contains(html, "src=\""));
    for (const char* id : {"(a) NAS-DQN beats the fixed baselines", "(b) NAS-DQN converges about 3",
                           "(c) NAS-DQN has lower variance", "(d) NAS-DQN&#39;s compute overhead"}) {
      INFO(id);
      CHECK(contains(html, id));
    }
    CHECK(contains(html, "inconclusive (agents medium, large not run)"));
    CHECK(contains(html, "dqn.gamma"));
    CHECK(contains(html, "&lt;b&gt;&amp;amp"));  // config text escaped
    CHECK_FALSE(contains(html, "<b>&amp"));
    const std::string md = read_text(dir / "summary.md");
    CHECK(contains(md, "SAMPLE standard deviation"));
    CHECK(contains(md, "(a) NAS-DQN beats the fixed baselines"));
    CHECK(contains(md, "0 of 2 reached"));
  }

  SUBCASE("the same runs give the same bytes") {
    const std::string first = read_text(dir / "report.html");
    const std::string json = read_text(dir / "summary.json");
    REQUIRE(build_report(dir.string(), &error));
    CHECK(read_text(dir / "report.html") == first);
    CHECK(read_text(dir / "summary.json") == json);
  }
}

TEST_CASE("build_report without runs fails with a clear message") {
  const fs::path dir = fresh_dir("report_empty");
  std::string error;
  CHECK_FALSE(build_report(dir.string(), &error));
  CHECK(contains(error, "no runs"));
  CHECK_FALSE(fs::exists(dir / "report.html"));

  error.clear();
  CHECK_FALSE(build_report((dir / "does-not-exist").string(), &error));
  CHECK(contains(error, "cannot list"));
}

TEST_CASE("odd agent names are escaped everywhere and runs with one file still count") {
  const fs::path dir = fresh_dir("report_odd");
  std::vector<Episode> eps;
  for (int e = 1; e <= 30; ++e) eps.push_back({static_cast<double>(e), 2, 32, "relu"});
  write_episodes(dir, "a<b&\"c'", 1, eps);
  write_run_json(dir, "nas", 3, 5.0, 0.1);  // run.json only, no episodes
  std::string error;
  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);
  for (const auto& entry : fs::directory_iterator(dir / "figures")) check_svg(read_text(entry.path()), entry.path().string());
  const std::string html = read_text(dir / "report.html");
  const XmlResult x = check_markup(html, true);
  INFO(x.error);
  CHECK(x.ok);
  CHECK(contains(html, "a&lt;b&amp;&quot;c&#39;"));
  JsonValue v;
  REQUIRE(parse_json(read_text(dir / "summary.json"), &v, &error));
  CHECK(json_member(v, "agents")->items.size() == 2);
  const std::string csv = read_text(dir / "summary.csv");
  CHECK(contains(csv, "nas,3,,,,,5,0.1,"));
  CHECK(contains(csv, "\"a<b&\"\"c'\",1,"));
}

TEST_CASE("run files: names, torn lines and architecture names") {
  std::string agent;
  unsigned seed = 0;
  RunFileKind kind = RunFileKind::kEpisodes;
  REQUIRE(parse_run_file_name("nas-seed12.csv", &agent, &seed, &kind));
  CHECK(agent == "nas");
  CHECK(seed == 12);
  CHECK(kind == RunFileKind::kEpisodes);
  REQUIRE(parse_run_file_name("my-agent-seed3-decisions.csv", &agent, &seed, &kind));
  CHECK(agent == "my-agent");
  CHECK(seed == 3);
  CHECK(kind == RunFileKind::kDecisions);
  REQUIRE(parse_run_file_name("large-seed1-run.json", &agent, &seed, &kind));
  CHECK(kind == RunFileKind::kRunJson);
  CHECK_FALSE(parse_run_file_name("summary.csv", &agent, &seed, &kind));
  CHECK_FALSE(parse_run_file_name("nas-seed.csv", &agent, &seed, &kind));
  CHECK_FALSE(parse_run_file_name("nas-seed01.csv", &agent, &seed, &kind));
  CHECK(run_arch_name("4", "128", "leaky_relu") == "4x128-lrelu");

  const std::vector<std::string> names = paper_arch_names();
  REQUIRE(names.size() == 27);
  CHECK(names[0] == "2x32-relu");
  CHECK(names[1] == "2x32-tanh");
  CHECK(names[2] == "2x32-lrelu");
  CHECK(names[3] == "2x64-relu");
  CHECK(names[26] == "4x128-lrelu");

  CHECK(ordered_agents({"zeta", "large", "alpha", "nas", "small", "random", "medium", "nas"}) ==
        std::vector<std::string>{"nas", "random", "small", "medium", "large", "alpha", "zeta"});
  CHECK(ordered_agents({"random-fp", "large", "nas-fp", "random", "nas", "alpha"}) ==
        std::vector<std::string>{"nas", "nas-fp", "random", "random-fp", "large", "alpha"});
}

TEST_CASE("json_mini accepts valid JSON and rejects what is not") {
  JsonValue v;
  std::string error;
  CHECK(parse_json("{\"a\": [1, -2.5e3, true, null, \"x\\u00e9\\ud83d\\ude00\"], \"b\": {}}", &v, &error));
  CHECK(json_member(v, "a")->items[4].text == "x\xc3\xa9\xf0\x9f\x98\x80");
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "01", "1.", "NaN", "[1] 2", "\"\x01\"", "{'a': 1}",
                          "\"\\ud800\""}) {
    INFO(bad);
    CHECK_FALSE(parse_json(bad, &v, &error));
  }
  CHECK(json_number_literal(std::nan("")) == "null");
  CHECK(json_string_literal("a\"b\\\n\x01") == "\"a\\\"b\\\\\\n\\u0001\"");
}

TEST_CASE("claims: paper-like runs support all four claims") {
  const std::vector<ClaimResult> c = judge(paper_like_runs());
  for (const char* id : {"a", "b", "c", "d"}) {
    INFO(claim(c, id).evidence);
    CHECK(claim(c, id).verdict == Verdict::kSupported);
  }
  // The never-converging large agent gives only a lower bound on the speed-up.
  CHECK(contains(claim(c, "b").evidence, "speed-up >= "));
}

TEST_CASE("claims: contrary runs are reported as not supported") {
  std::vector<RunMetrics> r = paper_like_runs();
  for (RunMetrics& m : r) {
    if (m.agent == "medium") m.final_mean += 100.0;                          // medium now beats nas
    if (m.agent == "random") m.episodes_to_threshold = 500;                  // only 5x slower
    if (m.agent == "small") m.final_std = 1.0;                               // small steadier than nas
    if (m.agent == "nas") m.switch_seconds = 10.0;                           // 10% of training time
  }
  const std::vector<ClaimResult> c = judge(r);
  for (const char* id : {"a", "b", "c", "d"}) {
    INFO(claim(c, id).evidence);
    CHECK(claim(c, id).verdict == Verdict::kNotSupported);
  }
}

TEST_CASE("claims: overlapping seeds, missing agents and single runs are inconclusive") {
  std::vector<RunMetrics> r = paper_like_runs();
  // medium {204, 206, 190} vs nas {200, 210, 205}: nas mean higher, but
  // P(beat) = 6/9 < 0.75.
  const double medium[] = {204, 206, 190};
  for (RunMetrics& m : r) {
    if (m.agent == "medium") m.final_mean = medium[m.seed - 1];
  }
  std::vector<ClaimResult> c = judge(r);
  CHECK(claim(c, "a").verdict == Verdict::kInconclusive);
  CHECK(claim(c, "a").qualifier == "differences within seed noise");

  std::vector<RunMetrics> no_large;
  for (const RunMetrics& m : paper_like_runs()) {
    if (m.agent != "large") no_large.push_back(m);
  }
  c = judge(no_large);
  for (const char* id : {"a", "b", "c", "d"}) {
    CHECK(claim(c, id).verdict == Verdict::kInconclusive);
    CHECK(claim(c, id).qualifier == "agent large not run");
  }
  CHECK(claim_line(claim(c, "a")).find("inconclusive (agent large not run)") != std::string::npos);

  std::vector<RunMetrics> one_seed;
  for (const RunMetrics& m : paper_like_runs()) {
    if (m.seed == 1) one_seed.push_back(m);
  }
  c = judge(one_seed);
  CHECK(claim(c, "a").verdict == Verdict::kInconclusive);  // 1 run per agent cannot support

  std::vector<RunMetrics> nas_never;
  for (RunMetrics m : paper_like_runs()) {
    if (m.agent == "nas") m.episodes_to_threshold.reset();
    nas_never.push_back(m);
  }
  CHECK(claim(judge(nas_never), "b").verdict == Verdict::kNotSupported);
}

TEST_CASE("axes: nice ticks, and no stall on ranges of a few ulps or non-finite ranges") {
  const Ticks t = nice_ticks(1.0, 2000.0, 8);
  CHECK(t.lo == 0.0);
  CHECK(t.hi == 2000.0);
  CHECK(t.step == 200.0);
  CHECK(t.values.size() == 11);
  CHECK(tick_label(0.25, 0.05) == "0.25");
  CHECK(tick_label(-0.0, 0.5) == "0.0");
  const Ticks tiny = nice_ticks(1.0, std::nextafter(1.0, 2.0), 6);
  CHECK(tiny.values.size() < 20);
  CHECK(nice_ticks(-1e308, 1e308, 6).values.size() < 20);
  CHECK(nice_ticks(std::nan(""), 1.0, 6).values.size() < 20);

  // A rolling mean of a constant 0.1 differs from 0.1 in the last bits.
  LineChart chart;
  chart.frame.title = "flat";
  LineSeries s;
  s.label = "flat";
  s.colour = "#000000";
  for (int e = 1; e <= 300; ++e) s.x.push_back(e);
  s.y = rolling_mean(std::vector<double>(300, 0.1), 50);
  chart.series.push_back(s);
  check_svg(render_line_chart(chart), "flat line chart");
}
