#include "race_update.h"

#include <new>

#include "agent_table.h"
#include "architecture_update.h"
#include "checkpoint_io.h"
#include "check_rollouts.h"
#include "checks.h"
#include "distill.h"
#include "params_copy.h"
#include "pool_agent.h"

namespace nasdqn {
namespace {

MlpView online_of(const Trainer& t, std::uint32_t slot) {
  return MlpView{t.space.configs[t.race.config[slot]], t.race.online[slot]};
}

MlpView target_of(const Trainer& t, std::uint32_t slot) {
  return MlpView{t.space.configs[t.race.config[slot]], t.race.target[slot]};
}

std::size_t macs_of(const Trainer& t, std::uint32_t slot) { return arch_macs(t.space.configs[t.race.config[slot]]); }

// The incumbent acts: it is trainer.online / trainer.target and c_current.
void seat_incumbent(Trainer& t, std::uint8_t slot) {
  t.race.incumbent = slot;
  t.current = t.race.config[slot];
  t.online = online_of(t, slot);
  t.target = target_of(t, slot);
}

// The cheapest configuration per action, the lowest index on ties.
std::uint16_t smallest_config(const SearchSpace& space) {
  std::uint16_t best = 0;
  for (std::uint16_t k = 1; k < space.size; ++k) {
    if (arch_macs(space.configs[k]) < arch_macs(space.configs[best])) best = k;
  }
  return best;
}

// The fallback once the controller has named racing configurations
// kRaceNominationDraws times: C_best's order, then the space's. Validation
// keeps K + 1 <= |space|, so some configuration is always free.
std::uint16_t first_free(const Controller& ctl, const SearchSpace& space, const bool* racing) {
  for (std::uint32_t k = 0; k < ctl.best_count; ++k) {
    if (!racing[ctl.best_index[k]]) return ctl.best_index[k];
  }
  for (std::uint16_t c = 0; c < space.size; ++c) {
    if (!racing[c]) return c;
  }
  return 0;
}

// learned: controller_sample until it names a free configuration (bounded);
// `trace` receives the first draw's trace. uniform: one draw over the free
// configurations in index order.
std::uint16_t nominate(Trainer& t, const bool* racing, SampleTrace* trace) {
  if (t.config.race.nomination == RaceNomination::kLearned) {
    for (std::uint32_t draw = 0; draw < kRaceNominationDraws; ++draw) {
      const std::uint16_t c = controller_sample(t.controller, t.controller_rng, draw == 0u ? trace : nullptr);
      if (!racing[c]) return c;
    }
    return first_free(t.controller, t.space, racing);
  }
  std::uint32_t free = 0;
  for (std::uint16_t c = 0; c < t.space.size; ++c) free += racing[c] ? 0u : 1u;
  std::uint32_t pick = rng_below(t.controller_rng, free);
  std::uint16_t chosen = 0;
  for (std::uint16_t c = 0; c < t.space.size; ++c) {
    if (racing[c]) continue;
    if (pick == 0u) {
      chosen = c;
      break;
    }
    pick -= 1u;
  }
  if (trace != nullptr) {
    *trace = SampleTrace{};
    trace->epsilon = 1.0f;
    trace->explored = true;
    trace->chosen = chosen;
  }
  return chosen;
}

// How a nominee's restart went: its probe fit to the incumbent after the
// transfer and after distillation.
struct Restart {
  bool exact = false;
  ProbeFit before;
  ProbeFit after;
  std::uint32_t steps = 0;
};

// A nominee in `slot`: a fresh initialisation, then (when `from_incumbent`)
// the incumbent's function by the preserving transfer and distillation;
// its target a copy of it.
Restart restart_candidate(Trainer& t, std::uint8_t slot, bool from_incumbent) {
  const MlpView net = online_of(t, slot);
  mlp_init(net, t.init_rng);
  Restart r;
  if (from_incumbent) {
    r.exact = transfer_weights_preserve(t.online, net);
    const ProbeSet probes = trainer_probes(t);
    mlp_forward(t.online, probes.x, probes.count, t.probe_scratch_a, t.probe_scratch_b, t.probe_q_old);
    r.before = measure_probe_fit(net, probes);
    r.after = r.before;
    // D is never empty after an episode; distillation must not sample an
    // empty ring even so.
    if (t.replay.size > 0u) {
      const DistillResult d = distill(t.config.transfer, t.online, net, t.replay, t.config.dqn.batch_size,
                                      t.distill_rng, t.work, trainer_distill_memory(t), probes, r.before);
      r.steps = d.steps;
      r.after = d.fit;
    }
  }
  copy_params(net.params, t.race.target[slot], param_count(net.arch));
  return r;
}

// Whether slot s's score beats slot b's: a finite score beats a non-finite
// one, a higher score a lower one, and on equal scores fewer MACs win.
bool beats(const Trainer& t, std::uint32_t s, std::uint32_t b) {
  const float a = t.race.score[s];
  const float c = t.race.score[b];
  if (!is_finite(a)) return false;
  if (!is_finite(c)) return true;
  if (a != c) return a > c;
  return macs_of(t, s) < macs_of(t, b);
}

// The best score; full ties keep the incumbent (it is the starting point),
// then the lower slot.
std::uint8_t pick_winner(const Trainer& t) {
  std::uint8_t best = t.race.incumbent;
  for (std::uint8_t s = 0; s < t.race.candidates; ++s) {
    if (s != best && beats(t, s, best)) best = s;
  }
  return best;
}

void record_restart(const Restart& r, DecisionRecord& rec) {
  rec.transfer_exact = r.exact;
  rec.q_drift_max = r.before.max_abs;
  rec.q_drift_mean = r.before.mean_abs;
  rec.q_drift_rel_rmse = r.before.rel_rmse;
  rec.greedy_agreement = r.before.agreement;
  rec.q_drift_max_after = r.after.max_abs;
  rec.q_drift_mean_after = r.after.mean_abs;
  rec.q_drift_rel_rmse_after = r.after.rel_rmse;
  rec.greedy_agreement_after = r.after.agreement;
}

// Every slot but the incumbent's and the dethroned incumbent's gets a new
// nominee, in slot order; each names a configuration not racing on.
void nominate_round(Trainer& t, std::uint8_t dethroned, DecisionRecord& rec) {
  RaceState& r = t.race;
  bool racing[kMaxSearchSpace] = {};
  racing[r.config[r.incumbent]] = true;
  racing[r.config[dethroned]] = true;
  const bool distil = t.config.race.restart == RaceRestart::kDistill;
  bool have_worst = false;
  for (std::uint8_t s = 0; s < r.candidates; ++s) {
    if (s == r.incumbent || s == dethroned) continue;
    const std::uint16_t c = nominate(t, racing, rec.race_nominated == 0u ? &rec.sample : nullptr);
    racing[c] = true;
    r.config[s] = c;
    r.evaluated[s] = false;
    r.nominations += 1u;
    rec.race_nominated = static_cast<std::uint8_t>(rec.race_nominated + 1u);
    const Restart restart = restart_candidate(t, s, distil);
    rec.distill_steps += restart.steps;
    // The record keeps the least faithful restart.
    if (distil && (!have_worst || restart.after.rel_rmse > rec.q_drift_rel_rmse_after)) {
      record_restart(restart, rec);
      have_worst = true;
    }
  }
  if (have_worst) rec.transfer_mode = TransferMode::kPreserveDistill;
}

}  // namespace

void race_start(Trainer& t) {
  RaceState& r = t.race;
  r.candidates = static_cast<std::uint8_t>(t.config.race.challengers + 1u);
  r.random_return = draw_check_starts(t.config, t.config.race.eval_episodes, r.eval_starts);
  r.config[0] = smallest_config(t.space);
  seat_incumbent(t, 0);
  mlp_init(t.online, t.init_rng);
  copy_params(t.online.params, t.target.params, param_count(t.online.arch));
  bool racing[kMaxSearchSpace] = {};
  racing[r.config[0]] = true;
  for (std::uint8_t s = 1; s < r.candidates; ++s) {
    r.config[s] = nominate(t, racing, nullptr);
    racing[r.config[s]] = true;
    restart_candidate(t, s, false);
  }
}

DqnLearnResult race_learn(Trainer& t) {
  const DqnConfig& d = t.config.dqn;
  dqn_gather(d, t.replay, t.replay_rng, t.work);
  DqnLearnResult result = dqn_learn(d, t.online, t.target, t.work);
  for (std::uint8_t s = 0; s < t.race.candidates; ++s) {
    if (s == t.race.incumbent) continue;
    const DqnLearnResult c = dqn_learn(d, online_of(t, s), target_of(t, s), t.work);
    result.td_finite = result.td_finite && c.td_finite;
  }
  return result;
}

bool race_params_finite(const Trainer& t) {
  for (std::uint8_t s = 0; s < t.race.candidates; ++s) {
    if (!params_finite(t.race.online[s], param_count(t.space.configs[t.race.config[s]]))) return false;
  }
  return true;
}

void race_sync_targets(Trainer& t) {
  for (std::uint8_t s = 0; s < t.race.candidates; ++s) {
    copy_params(t.race.online[s], t.race.target[s], param_count(t.space.configs[t.race.config[s]]));
  }
}

bool race_check(Trainer& t, DecisionRecord& rec) {
  RaceState& r = t.race;
  const float w = t.config.select.cost_weight;
  const std::uint8_t before = r.incumbent;
  rec.race_check = true;
  rec.race_candidates = r.candidates;
  r.checks += 1u;
  for (std::uint8_t s = 0; s < r.candidates; ++s) {
    const ReturnStats stats = evaluate_from_starts(t, online_of(t, s), r.eval_starts, t.config.race.eval_episodes);
    const std::size_t macs = macs_of(t, s);
    r.eval_mean[s] = stats.mean;
    r.eval_std[s] = return_stats_std(stats);
    r.score[s] = stats.mean - w * (static_cast<float>(macs) / 1000.0f);
    r.evaluated[s] = true;
    rec.race_config[s] = r.config[s];
    rec.race_eval_mean[s] = r.eval_mean[s];
    rec.race_eval_std[s] = r.eval_std[s];
    rec.race_macs[s] = static_cast<std::uint32_t>(macs);
    rec.race_score[s] = r.score[s];
  }
  if (t.config.race.nomination == RaceNomination::kLearned) {
    for (std::uint8_t s = 0; s < r.candidates; ++s) controller_update_score(t.controller, r.config[s], r.eval_mean[s]);
    rec.score_updated = true;
  }
  const std::uint8_t winner = pick_winner(t);
  rec.race_chosen = winner;
  rec.promoted = winner != before;
  if (rec.promoted) {
    seat_incumbent(t, winner);  // no transfer: its weights, target and D as they are
    r.promotions += 1u;
    t.switches += 1u;
  }
  if (!trainer_finished(t)) nominate_round(t, before, rec);
  rec.sample.chosen = t.current;
  rec.epsilon_after = t.controller.epsilon;
  return rec.promoted;
}

int race_deployed_slot(const Trainer& t) {
  const RaceState& r = t.race;
  // The candidates by MACs (then configuration index), as deploy_pick
  // expects them: smallest first.
  std::uint8_t order[kMaxRaceCandidates];
  for (std::uint8_t s = 0; s < r.candidates; ++s) {
    std::uint8_t k = s;
    while (k > 0u) {
      const std::uint8_t prev = order[k - 1u];
      const bool after = macs_of(t, prev) > macs_of(t, s) ||
                         (macs_of(t, prev) == macs_of(t, s) && r.config[prev] > r.config[s]);
      if (!after) break;
      order[k] = prev;
      k = static_cast<std::uint8_t>(k - 1u);
    }
    order[k] = s;
  }
  float evals[kMaxRaceCandidates] = {};
  bool kept[kMaxRaceCandidates] = {};
  for (std::uint8_t k = 0; k < r.candidates; ++k) {
    evals[k] = r.eval_mean[order[k]];
    kept[k] = r.evaluated[order[k]] && is_finite(evals[k]);
  }
  const int pick = deploy_pick(t.config.deploy, evals, kept, r.candidates, r.random_return);
  return pick < 0 ? -1 : order[pick];
}

// --- the race's operations (agent_table.h) ---
namespace {
namespace race_agent {

// Candidates of a race configuration, bounded by the validated
// configuration, never by data.
std::uint32_t slots_of(const TrainerConfig& c) { return c.race.challengers + 1u; }

Status validate(const TrainerConfig& c) {
  NASDQN_RETURN_IF_ERROR(check_rollouts_possible(
      c, "race judges its candidates by greedy rollouts of a simulated plant; an external plant has none (use "
         "nas, nas-fp, random, random-fp or a fixed network)"));
  NASDQN_RETURN_IF_ERROR(search_space_validate(c.space));
  if (c.dqn.optimizer != DqnOptimizer::kSgd) {
    return make_error(StatusCode::kInvalidArgument,
                      "dqn.optimizer adam is not available to race (each candidate would need its own moments)");
  }
  NASDQN_RETURN_IF_ERROR(race_config_validate(c.race));
  if (c.race.challengers >= c.space.size) {
    return make_error(StatusCode::kInvalidArgument,
                      "race.challengers must be below the search space's size (each candidate races its own "
                      "configuration)");
  }
  return ok_status();
}

SearchSpace shapes(const TrainerConfig& c) { return c.space; }

void start(Trainer& t) { race_start(t); }
DqnLearnResult learn(Trainer& t) { return race_learn(t); }
void sync_targets(Trainer& t) { race_sync_targets(t); }
bool params_finite(const Trainer& t) { return race_params_finite(t); }

// It nominates by the learned controller; random-race draws uniformly
// itself and feeds nothing back.
ControllerKind controller(const TrainerConfig& c) {
  return c.race.nomination == RaceNomination::kLearned ? ControllerKind::kLearned : ControllerKind::kRandom;
}

std::uint32_t interval(const TrainerConfig& c) { return c.race.interval_episodes; }

// A nominee restarted by distillation from the incumbent.
bool carves_distill_moments(const TrainerConfig& c, const SearchSpace&) {
  return c.race.restart == RaceRestart::kDistill && c.race.challengers > 0u;
}

// K + 1 (online, target) pairs at the space's largest size, in place of the
// pool, and the evaluation's start states.
void carve(const TrainerConfig& c, const SearchSpace& space, std::size_t state_size, Arena& arena, GrowState&,
           RaceState& race, TrainerFootprint& fp) {
  ::new (static_cast<void*>(&race)) RaceState();  // the trainer's state union now holds the race's
  const std::size_t mark = arena.used;
  const std::size_t max_params = max_param_count(space);
  for (std::uint32_t k = 0; k < slots_of(c); ++k) {
    race.online[k] = arena_take<float>(arena, max_params);
    race.target[k] = arena_take<float>(arena, max_params);
  }
  race.eval_starts = arena_take<float>(arena, state_size * static_cast<std::size_t>(c.race.eval_episodes));
  fp.race = arena.used - mark;
}

// The race replaces lines 21-30 with its evaluation (nasdqn/race.h): a
// promotion transfers nothing and prunes nothing.
bool update(Trainer& t, DecisionRecord& rec) {
  rec.replay_before = t.replay.size;
  rec.replay_after = t.replay.size;
  return race_check(t, rec);
}

MlpView deployed(const Trainer& t) {
  const int slot = race_deployed_slot(t);
  if (slot < 0) return t.online;
  return online_of(t, static_cast<std::uint32_t>(slot));
}

std::uint32_t candidate_count(const Trainer& t) { return t.race.candidates; }

TrainerCandidate candidate(const Trainer& t, std::uint32_t k) {
  if (k >= t.race.candidates) return TrainerCandidate{};
  TrainerCandidate c;
  c.network = online_of(t, k);
  c.acting = k == t.race.incumbent;
  c.evaluated = t.race.evaluated[k];
  c.evaluation = t.race.eval_mean[k];
  return c;
}

float random_return(const Trainer& t) { return t.race.random_return; }

// Its start states and random-policy return follow from the configuration
// at init; its candidates' weights follow the state.
template <typename IO>
void io_state(IO& io, Trainer& t) {
  RaceState& r = t.race;
  for (std::uint32_t s = 0; s < slots_of(t.config); ++s) {
    io.u16(r.config[s]);
    io.boolean(r.evaluated[s]);
    io.f32(r.eval_mean[s]);
    io.f32(r.eval_std[s]);
    io.f32(r.score[s]);
  }
  io.u8(r.incumbent);
  io.u32(r.checks);
  io.u32(r.promotions);
  io.u32(r.nominations);
}

void write_state(const Trainer& t, ByteWriter& w) { write_described<io_state<WriteIO>>(t, w); }
void read_state(Trainer& t, ByteReader& r) { read_described<io_state<ReadIO>>(t, r); }

const char* check_state(const Trainer& s) {
  const RaceState& r = s.race;
  const std::uint32_t slots = slots_of(s.config);
  bool racing[kMaxSearchSpace] = {};
  for (std::uint32_t k = 0; k < slots; ++k) {
    if (r.config[k] >= s.space.size || racing[r.config[k]]) {
      return "checkpoint race candidates are not distinct configurations of the space";
    }
    racing[r.config[k]] = true;
  }
  if (r.incumbent >= slots || s.current != r.config[r.incumbent]) return "checkpoint race incumbent is not one of its candidates";
  if (r.checks > s.arch_updates || r.promotions > r.checks || s.switches != r.promotions || s.deploy_previous)
    return "checkpoint race counters are inconsistent";
  return nullptr;
}

// Every candidate, the incumbent among them, in slot order: online, then
// target.
std::size_t stored_params(const Trainer& t) {
  std::size_t n = 0;
  for (std::uint32_t s = 0; s < slots_of(t.config); ++s) n += 2u * param_count(t.space.configs[t.race.config[s]]);
  return n;
}

void write_params(const Trainer& t, ByteWriter& w) {
  for (std::uint32_t s = 0; s < slots_of(t.config); ++s) {
    const std::size_t m = param_count(t.space.configs[t.race.config[s]]);
    for (std::size_t k = 0; k < m; ++k) w.f32(t.race.online[s][k]);
    for (std::size_t k = 0; k < m; ++k) w.f32(t.race.target[s][k]);
  }
}

void read_params(Trainer& t, const ArchConfig& arch, ByteReader& r) {
  for (std::uint32_t s = 0; s < slots_of(t.config); ++s) {
    const std::size_t m = param_count(t.space.configs[t.race.config[s]]);
    for (std::size_t k = 0; k < m; ++k) t.race.online[s][k] = r.f32();
    for (std::size_t k = 0; k < m; ++k) t.race.target[s][k] = r.f32();
  }
  t.active_slot = 0;
  t.online = MlpView{arch, t.race.online[t.race.incumbent]};
  t.target = MlpView{arch, t.race.target[t.race.incumbent]};
}

std::size_t capacity_params(const TrainerConfig& c, std::size_t max_params) {
  return pool_agent::capacity_params(c, max_params) + 2u * slots_of(c) * max_params;
}

}  // namespace race_agent
}  // namespace

extern const AgentOps kRaceOps = {
    race_agent::validate,
    race_agent::shapes,
    race_agent::controller,
    race_agent::interval,
    true,  // updates_after_final_episode
    false,  // uses_pool
    race_agent::carves_distill_moments,
    race_agent::carve,
    race_agent::start,
    race_agent::learn,
    race_agent::sync_targets,
    race_agent::params_finite,
    race_agent::update,
    race_agent::deployed,
    race_agent::candidate_count,
    race_agent::candidate,
    race_agent::random_return,
};

extern const AgentCheckpointOps kRaceCheckpointOps = {
    race_agent::write_state,
    race_agent::read_state,
    race_agent::check_state,
    race_agent::stored_params,
    race_agent::write_params,
    race_agent::read_params,
    race_agent::capacity_params,
};

}  // namespace nasdqn
