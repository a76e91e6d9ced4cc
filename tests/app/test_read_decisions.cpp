// The decisions CSV parser (parse_decisions_text): updates 1, 2, 3, ... at
// increasing episodes, each starting from the network the one before left;
// every column the report uses checked; reading stops at the first row
// that breaks a rule, with one warning naming the file and the line.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "report/run_reader.h"
#include "common/run_files.h"

using namespace nasdqn_app;

namespace {

const char* const kFile = "nas-seed1-decisions.csv";

std::vector<std::string> header_names() {
  std::vector<std::string> names(1);
  for (const char c : std::string(kDecisionCsvHeader)) {
    if (c == ',') {
      names.emplace_back();
    } else {
      names.back() += c;
    }
  }
  return names;
}

// A row of the full format: 0 in every column not given.
std::string row(const std::map<std::string, std::string>& values) {
  std::string out;
  for (const std::string& name : header_names()) {
    const auto it = values.find(name);
    out += (out.empty() ? "" : ",") + (it == values.end() ? std::string(name == "transfer_mode" ? "overlap" : "0")
                                                          : it->second);
  }
  return out + "\n";
}

// Update k after episode 10k; odd updates switch 2x32-relu -> 3x64-tanh,
// even ones back, so the chain of networks holds.
std::string good_row(unsigned k) {
  const bool odd = k % 2 == 1;
  return row({{"update", std::to_string(k)},
              {"episode", std::to_string(10 * k)},
              {"previous", odd ? "2x32-relu" : "3x64-tanh"},
              {"chosen", odd ? "3x64-tanh" : "2x32-relu"},
              {"switched", "1"},
              {"transfer_mode", "preserve+distill"},
              {"q_drift_max", "0.25"},
              {"q_drift_rel_rmse", "0.125"},
              {"greedy_agreement", "0.75"},
              {"distill_steps", "200"},
              {"q_drift_rel_rmse_after", "nan"},
              {"greedy_agreement_after", "1"}});
}

std::string file_with(unsigned updates) {
  std::string text = std::string(kDecisionCsvHeader) + "\n";
  for (unsigned k = 1; k <= updates; ++k) text += good_row(k);
  return text;
}

RunData parse(const std::string& text) {
  RunData run;
  run.agent = "nas";
  run.seed = 1;
  parse_decisions_text(text, kFile, &run);
  return run;
}

}  // namespace

TEST_CASE("decisions: a complete file is read whole, every used column") {
  const RunData run = parse(file_with(3));
  CHECK(run.has_decisions);
  CHECK(run.warnings.empty());
  REQUIRE(run.decisions.size() == 3);
  const DecisionRow& d = run.decisions[1];
  CHECK(d.update == 2);
  CHECK(d.episode == 20);
  CHECK(d.previous == "3x64-tanh");
  CHECK(d.chosen == "2x32-relu");
  CHECK(d.switched);
  CHECK_FALSE(d.refused);
  CHECK(d.transfer_mode == "preserve+distill");
  CHECK(d.q_drift_max == 0.25);
  CHECK(d.q_drift_rel_rmse == 0.125);
  CHECK(d.greedy_agreement == 0.75);
  CHECK(d.distill_steps == 200);
  CHECK(std::isnan(d.q_drift_rel_rmse_after));  // NaN is a measurement, not damage
  CHECK(d.greedy_agreement_after == 1.0);

  SUBCASE("a file written before the transfer columns existed") {
    const RunData old = parse("update,episode,previous,chosen,switched\n1,5,2x32-relu,2x32-relu,0\n"
                              "2,10,2x32-relu,4x128-lrelu,1\n");
    REQUIRE(old.decisions.size() == 2);
    CHECK(old.warnings.empty());
    CHECK(old.decisions[1].transfer_mode == "overlap");
    CHECK(std::isnan(old.decisions[1].q_drift_max));
  }
}

TEST_CASE("decisions: a torn last line is never read") {
  const RunData run = parse(file_with(2) + good_row(3).substr(0, 20));
  CHECK(run.decisions.size() == 2);
  REQUIRE(run.warnings.size() == 1);
  CHECK(run.warnings[0] == "nas-seed1-decisions.csv line 4: incomplete last line (no newline); ignored");
}

TEST_CASE("decisions: reading stops at the first row that breaks a rule") {
  // Updates 1, 2 good; update 3 (line 4) damaged; updates 4, 5 after it.
  struct Case {
    std::map<std::string, std::string> change;  // on update 3's good row
    std::string problem;
  };
  const Case cases[] = {
      {{{"update", "4"}}, "update is '4', expected 3"},
      {{{"update", "2"}}, "update is '2', expected 3"},
      {{{"episode", "20"}}, "episode 20 is not after episode 20 of update 2"},
      {{{"episode", "15"}}, "episode 15 is not after episode 20 of update 2"},
      {{{"episode", "3O"}}, "episode '3O' is not an episode number (1, 2, ...)"},
      {{{"episode", "99999999999"}}, "episode '99999999999' is not an episode number (1, 2, ...)"},
      {{{"previous", "2x32-sigmoid"}}, "previous '2x32-sigmoid' is not an architecture name (such as 3x64-relu)"},
      {{{"chosen", "9x64-tanh"}}, "chosen '9x64-tanh' is not an architecture name (such as 3x64-relu)"},
      {{{"chosen", "3x064-tanh"}}, "chosen '3x064-tanh' is not an architecture name (such as 3x64-relu)"},
      {{{"chosen", ""}}, "chosen '' is not an architecture name (such as 3x64-relu)"},
      {{{"switched", "2"}}, "switched '2' is not 0 or 1"},
      {{{"explored", "true"}}, "explored 'true' is not 0 or 1"},
      {{{"refused", ""}}, "refused '' is not 0 or 1"},
      {{{"transfer_exact", "-1"}}, "transfer_exact '-1' is not 0 or 1"},
      {{{"transfer_mode", "copy"}}, "transfer_mode 'copy' is not overlap, preserve, distill or preserve+distill"},
      {{{"q_drift_max", "abc"}}, "q_drift_max 'abc' is not a number"},
      {{{"q_drift_max", "-0.5"}}, "q_drift_max '-0.5' is out of range"},
      {{{"greedy_agreement", "1.5"}}, "greedy_agreement '1.5' is out of range"},
      {{{"greedy_agreement_after", "1e999"}}, "greedy_agreement_after '1e999' is not a number"},
      {{{"distill_steps", "-1"}}, "distill_steps '-1' is not a whole number"},
      {{{"distill_steps", "4294967296"}}, "distill_steps '4294967296' is not a whole number"},
      {{{"refused", "1"}}, "switched and refused are both 1"},
      {{{"previous", "3x64-tanh"}, {"chosen", "4x128-relu"}},
       "previous '3x64-tanh' is not the network update 2 left ('2x32-relu')"},
      {{{"chosen", "2x32-relu"}}, "switched is 1 but chosen is previous ('2x32-relu')"},
  };
  for (const Case& c : cases) {
    std::map<std::string, std::string> values = {{"update", "3"},        {"episode", "30"},
                                                 {"previous", "2x32-relu"}, {"chosen", "3x64-tanh"},
                                                 {"switched", "1"}};
    for (const auto& kv : c.change) values[kv.first] = kv.second;
    INFO(c.problem);
    const RunData run = parse(file_with(2) + row(values) + good_row(4) + good_row(5));
    CHECK(run.has_decisions);
    CHECK(run.decisions.size() == 2);
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] ==
          "nas-seed1-decisions.csv line 4: " + c.problem + "; stopped here: this and 2 later lines ignored");
  }

  SUBCASE("a wrong field count") {
    const RunData run = parse(file_with(2) + "3,30,2x32-relu\n");
    CHECK(run.decisions.size() == 2);
    REQUIRE(run.warnings.size() == 1);
    // As many fields as the header this version writes has.
    std::size_t fields = 1;
    for (const char* p = kDecisionCsvHeader; *p != '\0'; ++p) fields += *p == ',' ? 1u : 0u;
    CHECK(run.warnings[0] == "nas-seed1-decisions.csv line 4: expected " + std::to_string(fields) +
                                 " fields, found 3; stopped here: this line ignored");
  }
  SUBCASE("the first update must be update 1 after an episode >= 1") {
    const RunData run = parse(std::string(kDecisionCsvHeader) + "\n" + good_row(2));
    CHECK(run.decisions.empty());
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == "nas-seed1-decisions.csv line 2: update is '2', expected 1; stopped here: this line "
                             "ignored");
    const RunData zero = parse(std::string(kDecisionCsvHeader) + "\n" + row({{"update", "1"}, {"previous", "2x32-relu"},
                                                                              {"chosen", "2x32-relu"}}));
    REQUIRE(zero.warnings.size() == 1);
    CHECK(zero.warnings[0] == "nas-seed1-decisions.csv line 2: episode '0' is not an episode number (1, 2, ...); "
                              "stopped here: this line ignored");
  }
  SUBCASE("a refused switch leaves the old network: the next update starts from it") {
    const std::string refused = row({{"update", "1"}, {"episode", "5"}, {"previous", "2x32-relu"},
                                     {"chosen", "4x128-relu"}, {"refused", "1"}});
    const std::string next = row({{"update", "2"}, {"episode", "10"}, {"previous", "2x32-relu"},
                                  {"chosen", "2x32-relu"}});
    const RunData run = parse(std::string(kDecisionCsvHeader) + "\n" + refused + next);
    CHECK(run.decisions.size() == 2);
    CHECK(run.warnings.empty());
  }
}

TEST_CASE("decisions: a file without 'update' and 'episode' columns gives no decisions") {
  struct Case {
    std::string text;
    std::string warning;
  };
  const Case cases[] = {
      {"", "nas-seed1-decisions.csv: empty file; decisions ignored"},
      {"update,previous\n1,2x32-relu\n",
       "nas-seed1-decisions.csv: no 'episode' column in the header; decisions ignored"},
      {"episode,previous\n1,2x32-relu\n",
       "nas-seed1-decisions.csv: no 'update' column in the header; decisions ignored"},
  };
  for (const Case& c : cases) {
    const RunData run = parse(c.text);
    CHECK_FALSE(run.has_decisions);
    CHECK(run.warnings == std::vector<std::string>{c.warning});
  }
}
