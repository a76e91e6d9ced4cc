#include "grow_update.h"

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

// Greedy rollouts of `net` from the check's start states, in order.
ReturnStats evaluate(Trainer& t, const MlpView& net) {
  return evaluate_from_starts(t, net, t.grow.eval_starts, t.config.grow.eval_episodes);
}

float scale_of(const GrowState& g) { return g.bound - g.random_return; }

// Builds the next rung in the idle pool slot: the online and the target
// network grow by the same exact transform (the new units start from the
// same fresh incoming weights in both), the sync schedule and the whole
// replay memory stay as they are, and epsilon-greedy explores again.
void grow_one_rung(Trainer& t, DecisionRecord& rec) {
  const std::uint16_t next = static_cast<std::uint16_t>(t.current + 1u);
  const std::uint8_t slot = static_cast<std::uint8_t>(1u - t.active_slot);
  const MlpView new_online{t.space.configs[next], t.slot_params[slot][0]};
  const MlpView new_target{t.space.configs[next], t.slot_params[slot][1]};
  mlp_init(new_online, t.init_rng);
  copy_params(new_online.params, new_target.params, param_count(new_online.arch));
  const bool online_exact = transfer_weights_preserve(t.online, new_online);
  const bool target_exact = transfer_weights_preserve(t.target, new_target);
  rec.transfer_exact = online_exact && target_exact;  // the ladder was validated exact
  const ProbeSet probes = trainer_probes(t);
  mlp_forward(t.online, probes.x, probes.count, t.probe_scratch_a, t.probe_scratch_b, t.probe_q_old);
  const ProbeFit fit = measure_probe_fit(new_online, probes);
  rec.q_drift_max = fit.max_abs;
  rec.q_drift_mean = fit.mean_abs;
  rec.q_drift_rel_rmse = fit.rel_rmse;
  rec.greedy_agreement = fit.agreement;
  rec.q_drift_max_after = fit.max_abs;
  rec.q_drift_mean_after = fit.mean_abs;
  rec.q_drift_rel_rmse_after = fit.rel_rmse;
  rec.greedy_agreement_after = fit.agreement;
  install_networks(t, slot, new_online, new_target);
  t.current = next;
  const float boost = t.config.grow.epsilon_on_growth;
  t.epsilon = t.epsilon > boost ? t.epsilon : boost;
  t.switches += 1u;
  t.grow.growths += 1u;
  t.grow.checks_on_rung = 0;
}

}  // namespace

void grow_start(Trainer& t) {
  GrowState& g = t.grow;
  g.random_return = draw_check_starts(t.config, t.config.grow.eval_episodes, g.eval_starts);
  // The best return an episode can have: the horizon at the plant's
  // largest reward per step (the pendulum's cos(theta) - lambda tau^2 <= 1).
  const PlantSpec plant = plant_spec(t.config.plant);
  g.bound = static_cast<float>(plant.horizon) * plant.reward_max;
}

bool grow_check(Trainer& t, DecisionRecord& rec) {
  GrowState& g = t.grow;
  const GrowConfig& cfg = t.config.grow;
  const std::uint16_t r = t.current;
  rec.grow_check = true;
  rec.transfer_mode = TransferMode::kPreserve;
  const ReturnStats stats = evaluate(t, t.online);
  const float e = stats.mean;
  rec.eval_mean = e;
  rec.eval_std = return_stats_std(stats);
  g.checks += 1u;
  g.checks_on_rung += 1u;
  // The rung's kept network: its best-evaluated one (a later one on ties:
  // it has trained longer). A non-finite evaluation is never kept.
  if (is_finite(e) && (!g.snapshot_kept[r] || e >= g.snapshot_eval[r])) {
    copy_params(t.online.params, g.snapshots[r], param_count(t.online.arch));
    g.snapshot_eval[r] = e;
    g.snapshot_kept[r] = true;
  }
  const float best = g.snapshot_kept[r] ? g.snapshot_eval[r] : e;
  rec.rung_best = best;
  constexpr std::uint32_t kRing = kMaxGrowPatience + 1u;
  g.best_history[(g.checks_on_rung - 1u) % kRing] = best;
  const float tolerance = cfg.plateau_tolerance * scale_of(g);
  rec.tolerance_return = tolerance;
  rec.headroom = g.bound - best;
  const bool enough = g.checks_on_rung > cfg.patience;
  if (enough) {
    rec.improvement = best - g.best_history[(g.checks_on_rung - 1u - cfg.patience) % kRing];
  }
  rec.plateau = enough && rec.improvement <= tolerance;
  rec.at_ceiling = rec.headroom <= tolerance;
  rec.helped = r == 0u || !g.snapshot_kept[r - 1u] || best > g.snapshot_eval[r - 1u] + tolerance;
  if (rec.plateau && !rec.helped && cfg.stop_when_unhelped) g.frozen = true;
  const bool room = r + 1u < t.space.size;
  if (rec.plateau && !g.frozen && !rec.at_ceiling && room && !trainer_finished(t)) {
    grow_one_rung(t, rec);
    rec.grew = true;
  }
  rec.frozen = g.frozen;
  return rec.grew;
}

int grow_deployed_rung(const Trainer& t) {
  return deploy_pick(t.config.deploy, t.grow.snapshot_eval, t.grow.snapshot_kept, t.space.size,
                     t.grow.random_return);
}

// --- grow's operations (agent_table.h) ---
namespace {
namespace grow_agent {

Status validate(const TrainerConfig& c) {
  NASDQN_RETURN_IF_ERROR(check_rollouts_possible(
      c, "grow judges each rung by greedy rollouts of a simulated plant; an external plant has none (use nas, "
         "nas-fp, random, random-fp or a fixed network)"));
  return grow_config_validate(c.grow);
}

SearchSpace shapes(const TrainerConfig& c) {
  SearchSpace s{};
  for (std::uint16_t k = 0; k < c.grow.ladder.size; ++k) s.configs[k] = c.grow.ladder.rungs[k];
  s.size = c.grow.ladder.size;
  return s;
}

// It grows by its own tests, rung 0 first.
ControllerKind controller(const TrainerConfig&) { return ControllerKind::kFixed; }

std::uint32_t interval(const TrainerConfig& c) { return c.grow.interval_episodes; }

bool carves_distill_moments(const TrainerConfig&, const SearchSpace&) { return false; }

// One network per rung (its best-evaluated one) and the check's start
// states.
void carve(const TrainerConfig& c, const SearchSpace& space, std::size_t state_size, Arena& arena, GrowState& g,
           RaceState&, TrainerFootprint& fp) {
  const std::size_t mark = arena.used;
  for (std::uint16_t k = 0; k < space.size; ++k) g.snapshots[k] = arena_take<float>(arena, param_count(space.configs[k]));
  g.eval_starts = arena_take<float>(arena, state_size * static_cast<std::size_t>(c.grow.eval_episodes));
  fp.kept = arena.used - mark;
}

void start(Trainer& t) {
  pool_agent::start(t);
  grow_start(t);
}

// grow replaces lines 21-30 with its check (nasdqn/grow.h): no controller,
// no prune, and a growth keeps everything learned.
bool update(Trainer& t, DecisionRecord& rec) {
  rec.replay_before = t.replay.size;
  rec.replay_after = t.replay.size;
  rec.sample.chosen = t.current;
  const bool grew = grow_check(t, rec);
  rec.sample.chosen = t.current;
  return grew;
}

MlpView deployed(const Trainer& t) {
  const int rung = grow_deployed_rung(t);
  if (rung < 0) return t.online;
  return MlpView{t.space.configs[rung], t.grow.snapshots[rung]};
}

std::uint32_t candidate_count(const Trainer& t) {
  std::uint32_t n = 0;
  for (std::uint16_t r = 0; r < t.space.size; ++r) n += t.grow.snapshot_kept[r] ? 1u : 0u;
  return n;
}

// The k-th kept rung's network.
TrainerCandidate candidate(const Trainer& t, std::uint32_t k) {
  for (std::uint16_t r = 0; r < t.space.size; ++r) {
    if (!t.grow.snapshot_kept[r]) continue;
    if (k-- != 0u) continue;
    TrainerCandidate c;
    c.network = MlpView{t.space.configs[r], t.grow.snapshots[r]};
    c.acting = false;  // a copy: the acting network trains on
    c.evaluated = true;
    c.evaluation = t.grow.snapshot_eval[r];
    return c;
  }
  return TrainerCandidate{};
}

float random_return(const Trainer& t) { return t.grow.random_return; }

// Bounded by the trainer's own ladder. Its start states, bound and
// random-policy return follow from the configuration at init.
template <typename IO>
void io_state(IO& io, Trainer& t) {
  GrowState& g = t.grow;
  for (std::uint16_t k = 0; k < t.space.size; ++k) {
    io.boolean(g.snapshot_kept[k]);
    io.f32(g.snapshot_eval[k]);
  }
  for (float& b : g.best_history) io.f32(b);
  io.u32(g.checks_on_rung);
  io.u32(g.checks);
  io.u32(g.growths);
  io.boolean(g.frozen);
}

void write_state(const Trainer& t, ByteWriter& w) { write_described<io_state<WriteIO>>(t, w); }
void read_state(Trainer& t, ByteReader& r) { read_described<io_state<ReadIO>>(t, r); }

const char* check_state(const Trainer& s) {
  if (s.grow.growths != s.current || s.switches != s.grow.growths || s.grow.checks > s.arch_updates ||
      s.grow.checks_on_rung > s.grow.checks)
    return "checkpoint grow counters are inconsistent";
  for (std::uint16_t k = 0; k < s.space.size; ++k) {
    if (s.grow.snapshot_kept[k] && (k > s.current || !is_finite(s.grow.snapshot_eval[k])))
      return "checkpoint keeps a network for a rung the run has not reached";
  }
  return nullptr;
}

std::size_t kept_params(const Trainer& t) {
  std::size_t n = 0;
  for (std::uint16_t k = 0; k < t.space.size; ++k) {
    if (t.grow.snapshot_kept[k]) n += param_count(t.space.configs[k]);
  }
  return n;
}

// The pool's networks, then the kept ones in rung order.
std::size_t stored_params(const Trainer& t) { return pool_agent::stored_params(t) + kept_params(t); }

void write_params(const Trainer& t, ByteWriter& w) {
  pool_agent::write_params(t, w);
  for (std::uint16_t r = 0; r < t.space.size; ++r) {
    if (!t.grow.snapshot_kept[r]) continue;
    const std::size_t m = param_count(t.space.configs[r]);
    for (std::size_t k = 0; k < m; ++k) w.f32(t.grow.snapshots[r][k]);
  }
}

void read_params(Trainer& t, const ArchConfig& arch, ByteReader& r) {
  pool_agent::read_params(t, arch, r);
  for (std::uint16_t rung = 0; rung < t.space.size; ++rung) {
    if (!t.grow.snapshot_kept[rung]) continue;
    const std::size_t m = param_count(t.space.configs[rung]);
    for (std::size_t k = 0; k < m; ++k) t.grow.snapshots[rung][k] = r.f32();
  }
}

std::size_t capacity_params(const TrainerConfig& c, std::size_t max_params) {
  const PlantSpec plant = plant_spec(c.plant);
  std::size_t kept = 0;
  for (std::uint16_t k = 0; k < c.grow.ladder.size; ++k) {
    kept += param_count(arch_for_sizes(c.grow.ladder.rungs[k], plant.observation_size, plant.action_count));
  }
  return pool_agent::capacity_params(c, max_params) + kept;
}

}  // namespace grow_agent
}  // namespace

extern const AgentOps kGrowOps = {
    grow_agent::validate,
    grow_agent::shapes,
    grow_agent::controller,
    grow_agent::interval,
    true,  // updates_after_final_episode
    true,  // uses_pool
    grow_agent::carves_distill_moments,
    grow_agent::carve,
    grow_agent::start,
    pool_agent::learn,
    pool_agent::sync_targets,
    pool_agent::params_finite,
    grow_agent::update,
    grow_agent::deployed,
    grow_agent::candidate_count,
    grow_agent::candidate,
    grow_agent::random_return,
};

extern const AgentCheckpointOps kGrowCheckpointOps = {
    grow_agent::write_state,
    grow_agent::read_state,
    grow_agent::check_state,
    grow_agent::stored_params,
    grow_agent::write_params,
    grow_agent::read_params,
    grow_agent::capacity_params,
};

}  // namespace nasdqn
