#include "report/report_claims.h"

#include <algorithm>
#include <cmath>

#include "report/report_format.h"

namespace nasdqn_app {
namespace {

enum class Outcome { kBetter, kWorse, kUnclear };

const char* outcome_text(Outcome o) {
  switch (o) {
    case Outcome::kBetter: return "NAS-DQN better";
    case Outcome::kWorse: return "NAS-DQN not better";
    case Outcome::kUnclear: return "within seed noise";
  }
  return "";
}

const char* const kFixed[] = {"small", "medium", "large"};
const char* const kOthers[] = {"random", "small", "medium", "large"};

std::string runs_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); }

// The agents a claim needs that have no usable value, as the qualifier
// "agent large not run" / "agents medium, large not run".
std::string missing_qualifier(const std::vector<std::string>& missing, const char* why) {
  if (missing.empty()) return "";
  std::string names;
  for (std::size_t i = 0; i < missing.size(); ++i) names += (i > 0 ? ", " : "") + missing[i];
  return std::string(missing.size() == 1 ? "agent " : "agents ") + names + " " + why;
}

// Splits the agents a claim lacks into those never run and those whose runs
// hold no value for it (no episodes yet, say), so the qualifier does not
// call a run that exists "not run".
std::string lacking_qualifier(const std::vector<AgentSummary>& agents, const std::vector<std::string>& lacking,
                              const char* empty_why) {
  std::vector<std::string> absent, empty;
  for (const std::string& name : lacking) (find_agent(agents, name) == nullptr ? absent : empty).push_back(name);
  const std::string a = missing_qualifier(absent, "not run");
  const std::string e = missing_qualifier(empty, empty_why);
  return a.empty() ? e : e.empty() ? a : a + "; " + e;
}

// The shared decision for one comparison of NAS-DQN with one other agent.
Outcome judge_pair(bool better_mean, double p_better, std::size_t n_nas, std::size_t n_other,
                   const ClaimRules& rules, std::string* note) {
  if (better_mean && p_better >= rules.p_support) {
    if (n_nas >= rules.min_runs && n_other >= rules.min_runs) return Outcome::kBetter;
    *note = ", too few runs to call it";
    return Outcome::kUnclear;
  }
  if (!better_mean && p_better <= rules.p_refute) return Outcome::kWorse;
  return Outcome::kUnclear;
}

// Supported when every comparison is better, not supported when any is
// worse, otherwise inconclusive; a missing agent makes it inconclusive
// whatever the others say (the evidence still lists them).
Verdict combine(const std::vector<Outcome>& outcomes, const std::string& missing, std::string* qualifier) {
  if (!missing.empty()) {
    *qualifier = missing;
    return Verdict::kInconclusive;
  }
  if (outcomes.empty()) return Verdict::kInconclusive;
  if (std::any_of(outcomes.begin(), outcomes.end(), [](Outcome o) { return o == Outcome::kWorse; })) {
    return Verdict::kNotSupported;
  }
  if (std::all_of(outcomes.begin(), outcomes.end(), [](Outcome o) { return o == Outcome::kBetter; })) {
    return Verdict::kSupported;
  }
  *qualifier = "differences within seed noise";
  return Verdict::kInconclusive;
}

std::string pair_rule(const ClaimRules& rules, const char* better) {
  return std::string("For each other agent: NAS-DQN counts as better when its mean is ") + better +
         " and P(a NAS-DQN run is " + better + " than a run of the other agent, ties 1/2) >= " +
         fmt_prob(rules.p_support) + " with at least " + std::to_string(rules.min_runs) +
         " runs per agent; as not better when its mean is not " + better + " and that P <= " +
         fmt_prob(rules.p_refute) +
         "; otherwise within seed noise. Supported when NAS-DQN is better than every one of them, not supported "
         "when it is not better than at least one of them, inconclusive otherwise.";
}

// Claims (a) and (c): a per-run metric compared agent by agent.
ClaimResult judge_metric_claim(const std::vector<AgentSummary>& agents, const ClaimRules& rules,
                               const std::vector<std::string>& others, bool higher_is_better,
                               MetricSummary AgentSummary::*metric, const char* metric_name) {
  ClaimResult r;
  const AgentSummary* nas = find_agent(agents, "nas");
  std::vector<std::string> missing;
  if (nas == nullptr || (nas->*metric).n == 0) missing.push_back("nas");
  std::vector<Outcome> outcomes;
  std::string evidence;
  if (nas != nullptr && (nas->*metric).n > 0) {
    const MetricSummary& m = nas->*metric;
    evidence = "NAS-DQN mean " + std::string(metric_name) + " " + fmt_num(m.mean) + " (" + runs_text(m.n) + ")";
  } else {
    evidence = "NAS-DQN has no runs with episodes";
  }
  for (const std::string& name : others) {
    const AgentSummary* o = find_agent(agents, name);
    if (o == nullptr || (o->*metric).n == 0) {
      missing.push_back(name);
      continue;
    }
    if (nas == nullptr || (nas->*metric).n == 0) continue;
    const MetricSummary& mn = nas->*metric;
    const MetricSummary& mo = o->*metric;
    const bool better_mean = higher_is_better ? mn.mean > mo.mean : mn.mean < mo.mean;
    const double p = higher_is_better ? probability_greater(mn.values, mo.values)
                                      : probability_greater(mo.values, mn.values);
    std::string note;
    const Outcome out = judge_pair(better_mean, p, mn.n, mo.n, rules, &note);
    outcomes.push_back(out);
    evidence += "; " + o->label + " " + fmt_num(mo.mean) + " (" + runs_text(mo.n) + "), P(NAS-DQN " +
                (higher_is_better ? "higher" : "lower") + ") " + fmt_prob(p) + ": " + outcome_text(out) + note;
  }
  r.verdict = combine(outcomes, lacking_qualifier(agents, missing, "without usable runs"), &r.qualifier);
  r.evidence = evidence + ".";
  r.rule = pair_rule(rules, higher_is_better ? "higher" : "lower");
  return r;
}

ClaimResult judge_speed(const std::vector<AgentSummary>& agents, const ClaimRules& rules) {
  ClaimResult r;
  r.id = "b";
  r.claim = "NAS-DQN converges about " + fmt_num(rules.fixed_speedup) + "\u00d7 faster than the fixed baselines and about " +
            fmt_num(rules.random_speedup) + "\u00d7 faster than Random-NAS (episodes to threshold)";
  r.rule = "Speed-up = mean episodes-to-threshold of the other agent / that of NAS-DQN. A run that never reached the "
           "threshold counts as not converged: it enters the mean at its episode count + 1, a lower bound on when it "
           "would have converged, so a speed-up over such runs is only a lower bound (\">=\") and one computed with such "
           "NAS-DQN runs only an upper bound (\"<=\"). \"About N\u00d7\" holds from N/" +
           fmt_num(rules.speedup_tolerance) + " upward; a comparison counts as met when the (bound on the) speed-up "
           "shows it, as failed when it shows the opposite, and as open otherwise; met also needs at least " +
           std::to_string(rules.min_runs) + " runs per agent. Supported when every comparison is met, not supported "
           "when any one fails or NAS-DQN never reached the threshold.";
  const AgentSummary* nas = find_agent(agents, "nas");
  std::vector<std::string> missing;
  if (nas == nullptr || nas->ett_censored.empty()) missing.push_back("nas");
  std::vector<Outcome> outcomes;
  std::string evidence;
  const bool nas_ok = missing.empty();
  if (nas_ok) {
    evidence = "NAS-DQN reached the threshold in " + std::to_string(nas->reached) + " of " +
               runs_text(nas->ett_censored.size()) + " (mean " +
               (nas->reached > 0 ? fmt_num(nas->episodes_to_threshold.mean) + " episodes over those" : std::string("n/a")) +
               ")";
    if (nas->reached == 0) outcomes.push_back(Outcome::kWorse);
  } else {
    evidence = "NAS-DQN has no runs with episodes";
  }
  for (const char* name : kOthers) {
    const AgentSummary* o = find_agent(agents, name);
    if (o == nullptr || o->ett_censored.empty()) {
      missing.push_back(name);
      continue;
    }
    if (!nas_ok || nas->reached == 0) {
      evidence += "; " + o->label + " reached it in " + std::to_string(o->reached) + " of " +
                  runs_text(o->ett_censored.size());
      continue;
    }
    const double target = std::string(name) == "random" ? rules.random_speedup : rules.fixed_speedup;
    const double need = target / rules.speedup_tolerance;
    const double ratio = mean_of(o->ett_censored) / mean_of(nas->ett_censored);
    const bool nas_censored = nas->censored > 0;
    const bool other_censored = o->censored > 0;
    Outcome out = Outcome::kUnclear;
    std::string bound;
    if (!nas_censored && !other_censored) {
      out = ratio >= need ? Outcome::kBetter : Outcome::kWorse;
    } else if (!nas_censored) {
      bound = ">= ";
      out = ratio >= need ? Outcome::kBetter : Outcome::kUnclear;
    } else if (!other_censored) {
      bound = "<= ";
      out = ratio < need ? Outcome::kWorse : Outcome::kUnclear;
    } else {
      bound = "unknown, about ";
    }
    std::string note;
    if (out == Outcome::kBetter && (nas->ett_censored.size() < rules.min_runs || o->ett_censored.size() < rules.min_runs)) {
      out = Outcome::kUnclear;
      note = ", too few runs to call it";
    }
    const char* verdict_word = out == Outcome::kBetter ? "met" : out == Outcome::kWorse ? "failed" : "open";
    evidence += "; " + o->label + " reached it in " + std::to_string(o->reached) + " of " +
                runs_text(o->ett_censored.size()) + ", speed-up " + bound + fmt_ratio(ratio) + " (about " +
                fmt_num(target) + "\u00d7 claimed, >= " + fmt_ratio(need) + " needed): " + verdict_word + note;
    outcomes.push_back(out);
  }
  r.verdict = combine(outcomes, lacking_qualifier(agents, missing, "without usable runs"), &r.qualifier);
  if (r.verdict == Verdict::kInconclusive && r.qualifier == "differences within seed noise") {
    r.qualifier = "censored or too few runs";
  }
  r.evidence = evidence + ".";
  return r;
}

ClaimResult judge_cost(const std::vector<AgentSummary>& agents, const ClaimRules& rules) {
  ClaimResult r;
  r.id = "d";
  r.claim = "NAS-DQN's compute overhead is negligible (training time)";
  r.rule = "Switch fraction = switch_seconds / train_seconds of each NAS-DQN run, averaged. Supported when it is <= " +
           fmt_percent(rules.max_switch_fraction) + " and NAS-DQN's mean train_seconds is at most " +
           fmt_ratio(rules.max_time_ratio) + " Random-NAS's and at most " + fmt_ratio(rules.max_time_ratio) +
           " the slowest fixed agent's; not supported when any of these fails. The ratios to the faster fixed agents "
           "are shown too: they include the cost of the larger networks NAS-DQN may choose, not of switching itself.";
  const AgentSummary* nas = find_agent(agents, "nas");
  std::vector<std::string> missing;
  for (const char* name : {"nas", "random", "small", "medium", "large"}) {
    const AgentSummary* a = find_agent(agents, name);
    if (a == nullptr) missing.push_back(name);
  }
  std::string qualifier = missing_qualifier(missing, "not run");
  std::vector<std::string> no_times;
  for (const char* name : {"nas", "random", "small", "medium", "large"}) {
    const AgentSummary* a = find_agent(agents, name);
    if (a != nullptr && a->train_seconds.n == 0) no_times.push_back(name);
  }
  if (qualifier.empty() && !no_times.empty()) qualifier = missing_qualifier(no_times, "without train_seconds (no run.json)");

  std::vector<Outcome> outcomes;
  std::string evidence;
  if (nas == nullptr || nas->train_seconds.n == 0) {
    evidence = "NAS-DQN has no recorded training time";
  } else {
    const double fraction = nas->switch_fraction.mean;
    if (nas->switch_fraction.n == 0) {
      if (qualifier.empty()) qualifier = "switch_seconds not recorded for nas";
      evidence = "NAS-DQN's switch time was not recorded";
    } else {
      const Outcome out = fraction <= rules.max_switch_fraction ? Outcome::kBetter : Outcome::kWorse;
      outcomes.push_back(out);
      evidence = "switching took " + fmt_percent(fraction) + " of NAS-DQN's training time (mean " +
                 fmt_num(nas->switch_seconds.mean) + " s of " + fmt_num(nas->train_seconds.mean) + " s): " +
                 (out == Outcome::kBetter ? "within" : "above") + " the " + fmt_percent(rules.max_switch_fraction) +
                 " allowance";
    }
    evidence += "; NAS-DQN's mean training time is";
    double slowest_fixed = -1.0;
    std::string slowest_label;
    bool first = true;
    for (const char* name : kOthers) {
      const AgentSummary* o = find_agent(agents, name);
      if (o == nullptr || o->train_seconds.n == 0 || !(o->train_seconds.mean > 0.0)) continue;
      const double ratio = nas->train_seconds.mean / o->train_seconds.mean;
      evidence += std::string(first ? " " : ", ") + fmt_ratio(ratio) + " " + o->label + "'s (" +
                  fmt_num(o->train_seconds.mean) + " s)";
      first = false;
      if (std::string(name) == "random") {
        outcomes.push_back(ratio <= rules.max_time_ratio ? Outcome::kBetter : Outcome::kWorse);
      } else if (o->train_seconds.mean > slowest_fixed) {
        slowest_fixed = o->train_seconds.mean;
        slowest_label = o->label;
      }
    }
    if (first) evidence += " not comparable (no other agent has a training time)";
    if (slowest_fixed > 0.0) {
      const double ratio = nas->train_seconds.mean / slowest_fixed;
      const Outcome out = ratio <= rules.max_time_ratio ? Outcome::kBetter : Outcome::kWorse;
      outcomes.push_back(out);
      evidence += "; against the slowest fixed agent (" + slowest_label + ") that is " +
                  (out == Outcome::kBetter ? "within" : "above") + " the " + fmt_ratio(rules.max_time_ratio) +
                  " allowance";
    }
  }
  r.verdict = combine(outcomes, qualifier, &r.qualifier);
  r.evidence = evidence + ".";
  return r;
}

}  // namespace

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::kSupported: return "supported";
    case Verdict::kNotSupported: return "not supported";
    case Verdict::kInconclusive: return "inconclusive";
  }
  return "inconclusive";
}

std::vector<ClaimResult> judge_claims(const std::vector<AgentSummary>& agents, const ClaimRules& rules) {
  std::vector<ClaimResult> out;
  const std::vector<std::string> fixed(std::begin(kFixed), std::end(kFixed));
  const std::vector<std::string> others(std::begin(kOthers), std::end(kOthers));

  ClaimResult a = judge_metric_claim(agents, rules, fixed, true, &AgentSummary::final_mean, "final return");
  a.id = "a";
  a.claim = "NAS-DQN beats the fixed baselines on final return (mean return of the final episodes)";
  out.push_back(a);

  out.push_back(judge_speed(agents, rules));

  ClaimResult c = judge_metric_claim(agents, rules, others, false, &AgentSummary::final_std, "final-window std");
  c.id = "c";
  c.claim = "NAS-DQN has lower variance than the other agents (std of returns over the final episodes)";
  out.push_back(c);

  out.push_back(judge_cost(agents, rules));
  return out;
}

std::string verdict_phrase(const ClaimResult& c) {
  std::string s = verdict_text(c.verdict);
  if (!c.qualifier.empty()) s += " (" + c.qualifier + ")";
  return s;
}

std::string claim_line(const ClaimResult& c) {
  return "(" + c.id + ") " + c.claim + ": " + verdict_phrase(c) + ". " + c.evidence;
}

}  // namespace nasdqn_app
