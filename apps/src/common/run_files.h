// The files one run writes under DIR/runs/, shared by the writer (the run
// loop) and the readers (report, resume). Changing a format here changes it
// for both sides at once.
//
// DIR/runs/<agent>-seed<K>.csv — one row per episode:
//   episode,return,layers,units,activation,epsilon,steps,mean_loss,wall_ms
//   episode 1-based; return, epsilon and mean_loss printed with %.9g (exact
//   float round trip); activation is relu|tanh|leaky_relu; mean_loss is the
//   mean over the episode's minibatch updates of their mean Huber loss (0
//   before updates start; nasdqn::EpisodeRecord); wall_ms is the episode's
//   own wall time in milliseconds (%.3f). Files written before mean_loss
//   existed lack the column and are read as they are.
//
// DIR/runs/<agent>-seed<K>-decisions.csv — one row per architecture update:
//   update,episode,previous,interval_score,score_updated,epsilon_k,
//   explore_draw,explored,choice_draw,best_configs,best_scores,best_z,
//   best_probs,chosen,switched,epsilon_after,q_drift_max,q_drift_mean,
//   replay_before,replay_after,transfer_mode,transfer_exact,
//   q_drift_rel_rmse,greedy_agreement,distill_steps,q_drift_max_after,
//   q_drift_mean_after,q_drift_rel_rmse_after,greedy_agreement_after,refused
//   previous/chosen and best_configs entries are architecture names such as
//   3x64-relu (see nasdqn::arch_name); list fields are ';'-separated (empty
//   when C_best is empty); booleans are 0/1; floats %.9g. The q_drift
//   columns are the transfer's error on the probe states (max and mean
//   |Q_old - Q_new|, relative RMSE, fraction of probes with the same greedy
//   action) right after the transfer and, with _after, after distillation;
//   transfer_mode is overlap|preserve|distill|preserve+distill; refused is 1
//   when the guard kept the old network (switched is then 0). Rows without
//   a switch carry 0 in the transfer columns. The last twelve columns are
//   the grow agent's check (nasdqn/grow.h; grow_check 1, all 0 for the other
//   agents): eval_mean and eval_std of the greedy evaluation on its own
//   start states, rung_best (best_r), improvement over the last `patience`
//   checks, tolerance (tol x scale, in return units), headroom (bound -
//   best_r), and the tests' outcomes plateau, at_ceiling, helped, grew,
//   frozen (0/1). A grow row's previous/chosen are the rungs before and
//   after the check; switched = grew. The last seven columns are the race's
//   evaluation (nasdqn/race.h; race_check 1, empty lists and 0 for the other
//   agents): candidates, the architecture names of its K + 1 candidate
//   slots in slot order, and in the same order candidate_evals and
//   candidate_stds (greedy mean and population std over the common start
//   states), candidate_macs (nasdqn::arch_macs) and candidate_scores
//   (eval - select.cost_weight x MACs / 1000), all ';'-separated; promoted
//   (0/1) whether the best score was not the incumbent. A race row's
//   previous/chosen are the incumbent before and after, switched =
//   promoted; C_best, z and P are what the first nomination saw after the
//   scores (none after the final evaluation); distill_steps sums the
//   nominees' distillation, and the transfer columns are the least faithful
//   of their restarts (race.restart=distill; overlap and 0 for scratch).
//
// DIR/runs/<agent>-seed<K>-run.json — one flat JSON object per run:
//   {"agent": "nas", "seed": 1, "episodes_planned": 2000,
//    "episodes_done": 2000, "interval": 200, "finished": true,
//    "train_seconds": 812.5, "switch_seconds": 0.0123, "switches": 7,
//    "total_steps": 400000, "total_updates": 399001,
//    "greedy_mean": 187.25, "greedy_std": 3.5}
//   train_seconds: wall time of the training loop, summed over the
//   invocations of a resumed run (after a SIGKILL, up to the checkpoint it
//   resumed from: run.json is rewritten after every checkpoint);
//   switch_seconds: the part spent in architecture updates (controller,
//   build, transfer, distillation, prune). greedy_mean and
//   greedy_std (%.9g; finished runs only): the final policy's greedy
//   evaluation, nasdqn::policy_evaluate over nasdqn::kEvaluationEpisodes
//   (100) episodes of the run's own pendulum configuration, initial states
//   from rng_for_stream(nasdqn::kEvaluationSeed = 1, kEvaluation): the same
//   states for every run; mean and population std of the returns.
//
// DIR/policies/<agent>-seed<K>.policy — the network a finished run trained
//   in its last interval (nasdqn::trainer_trained_network) as a policy blob
//   (format in nasdqn/policy.h), written atomically with the final
//   checkpoint; `nasdqn export` and `nasdqn evaluate` read it. When
//   Algorithm 1's update after the final episode switched, the online
//   network is a freshly transferred one that never trained: it is written
//   beside as <agent>-seed<K>-post-update.policy (export --post-update),
//   and run.json adds "final_switch": true and its greedy_mean_post_update.
//   A run stopped by divergence (nasdqn::trainer_diverged) is not finished
//   and adds "diverged": true, "diverged_episode" (1-based) and
//   "diverged_what" ("the TD error" or "the network's parameters"); its
//   checkpoint is the last one saved before, with finite weights.
//   Every run.json of a finished run names the deployed network:
//   "deployed_arch": "3x64-relu", "deployed_macs": 8576 (nasdqn::arch_macs).
//
// DIR/policies/<agent>-seed<K>-kept<R>.policy — grow and race: the R-th network
//   kept (0-based, one per rung reached, smallest first; each rung's
//   best-evaluated one). run.json then adds, as ';'-separated lists in that
//   order, "kept_archs", "kept_macs",
//   "kept_train_evals" (the trainer's own evaluation that chose it) and
//   "kept_greedy_means" (the report's evaluation, as greedy_mean), plus
//   "grow_random_return" (the random policy from the trainer's start states,
//   the reference of deploy.smallest_within), and "final_arch" with
//   "greedy_mean_final": the network the run ended with.
//   A finished race run writes the same files and members for its final
//   candidates (smallest first by MACs): kept_train_evals is the final
//   evaluation that ranked them, grow_random_return the random policy from
//   the race's start states, final_arch the incumbent.
//
// DIR/config.json — flat JSON object of every parameter used
//   ("dqn.gamma": 0.99, ..., "agents": "nas,random,small,medium,large",
//   "seeds": "1,2,3").
#pragma once

#include <string>

namespace nasdqn_app {

constexpr const char* kEpisodeCsvHeader =
    "episode,return,layers,units,activation,epsilon,steps,mean_loss,wall_ms";
constexpr const char* kDecisionCsvHeader =
    "update,episode,previous,interval_score,score_updated,epsilon_k,explore_draw,explored,"
    "choice_draw,best_configs,best_scores,best_z,best_probs,chosen,switched,epsilon_after,"
    "q_drift_max,q_drift_mean,replay_before,replay_after,transfer_mode,transfer_exact,"
    "q_drift_rel_rmse,greedy_agreement,distill_steps,q_drift_max_after,q_drift_mean_after,"
    "q_drift_rel_rmse_after,greedy_agreement_after,refused,grow_check,eval_mean,eval_std,rung_best,"
    "improvement,tolerance,headroom,plateau,at_ceiling,helped,grew,frozen,race_check,candidates,candidate_evals,"
    "candidate_stds,candidate_macs,candidate_scores,promoted";

// The agents of the paper's protocol, in report order.
constexpr const char* kPaperAgents[] = {"nas", "random", "small", "medium", "large"};

// "nas-seed3"
inline std::string run_stem(const std::string& agent, unsigned seed) {
  return agent + "-seed" + std::to_string(seed);
}
inline std::string episodes_csv_path(const std::string& dir, const std::string& stem) {
  return dir + "/runs/" + stem + ".csv";
}
inline std::string decisions_csv_path(const std::string& dir, const std::string& stem) {
  return dir + "/runs/" + stem + "-decisions.csv";
}
inline std::string run_json_path(const std::string& dir, const std::string& stem) {
  return dir + "/runs/" + stem + "-run.json";
}
inline std::string policy_path(const std::string& dir, const std::string& stem) {
  return dir + "/policies/" + stem + ".policy";
}
inline std::string post_update_policy_path(const std::string& dir, const std::string& stem) {
  return dir + "/policies/" + stem + "-post-update.policy";
}
inline std::string kept_policy_path(const std::string& dir, const std::string& stem, unsigned rung) {
  return dir + "/policies/" + stem + "-kept" + std::to_string(rung) + ".policy";
}

}  // namespace nasdqn_app
