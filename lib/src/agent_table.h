// One table of agent operations, indexed by AgentKind: every step in which
// agents differ, so that the trainer, the checkpoint and the deployment
// rules call the agent's operation instead of asking which agent it is.
// This table is the one place that dispatches on the agent kind; a new kind
// of agent is one file with its operations and one entry here. Internal to
// the library.
#pragma once

#include <cstddef>
#include <cstdint>

#include "arena.h"
#include "bytes.h"
#include "nasdqn/controller.h"
#include "nasdqn/records.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

struct AgentOps {
  // --- configuration (trainer_config_validate, trainer_footprint) ---
  // The agent's own rules beyond the fields every agent shares.
  Status (*validate)(const TrainerConfig& config);
  // The shapes it trains, before the plant's sizes are stamped on them.
  SearchSpace (*shapes)(const TrainerConfig& config);
  ControllerKind (*controller)(const TrainerConfig& config);
  // Episodes between its architecture updates (M, or its own interval).
  std::uint32_t (*interval)(const TrainerConfig& config);
  // Its update also runs after the final episode whatever
  // final_architecture_update says (its last check decides what it deploys).
  bool updates_after_final_episode;
  // The pool's two (online, target) slots hold its networks; false: it
  // carves its own (the race's candidates).
  bool uses_pool;
  // Distillation's Adam moments are carved for it.
  bool (*carves_distill_moments)(const TrainerConfig& config, const SearchSpace& space);
  // Its own memory, after the shared blocks: `kept` and `race` of the
  // footprint. `grow` and `race` are the trainer's state union; an agent
  // constructs the member it uses and touches no other.
  void (*carve)(const TrainerConfig& config, const SearchSpace& space, std::size_t state_size, Arena& arena,
                GrowState& grow, RaceState& race, TrainerFootprint& fp);

  // --- a run (trainer.cpp, architecture_update.cpp) ---
  // Algorithm 1's lines 1-4, or what the agent does instead.
  void (*start)(Trainer& trainer);
  // One minibatch update of what learns (the online network, or every
  // candidate) and the periodic target sync.
  DqnLearnResult (*learn)(Trainer& trainer);
  void (*sync_targets)(Trainer& trainer);
  bool (*params_finite)(const Trainer& trainer);
  // Lines 21-30 at the end of an interval, or the agent's check instead:
  // fills `rec`, returns whether the acting network changed.
  bool (*update)(Trainer& trainer, DecisionRecord& rec);
  // The network to deploy (trainer_trained_network).
  MlpView (*deployed)(const Trainer& trainer);
  // The networks it keeps beside the acting one (trainer_candidate): an
  // empty one for k at or beyond the count.
  std::uint32_t (*candidate_count)(const Trainer& trainer);
  TrainerCandidate (*candidate)(const Trainer& trainer, std::uint32_t k);
  float (*random_return)(const Trainer& trainer);
};

const AgentOps& agent_ops(AgentKind kind);

// An agent's part of a checkpoint (checkpoint.cpp). A table of its own, so
// that a firmware that never checkpoints links none of it.
struct AgentCheckpointOps {
  // Its scalar state, written and read in one order.
  void (*write_state)(const Trainer& trainer, ByteWriter& w);
  void (*read_state)(Trainer& staged, ByteReader& r);
  // Why the staged state cannot be this agent's, or null.
  const char* (*check_state)(const Trainer& staged);
  // Its networks (every float that follows the state but the learner's
  // Adam moments): how many floats, written, and read into `staged` (whose
  // acting network is `arch`).
  std::size_t (*stored_params)(const Trainer& staged);
  void (*write_params)(const Trainer& trainer, ByteWriter& w);
  void (*read_params)(Trainer& staged, const ArchConfig& arch, ByteReader& r);
  // Floats of networks a checkpoint of `config` can hold at most.
  std::size_t (*capacity_params)(const TrainerConfig& config, std::size_t max_params);
};

const AgentCheckpointOps& agent_checkpoint_ops(AgentKind kind);

// The shapes a trainer of `config` trains (its agent's, at the plant's
// sizes): Trainer::space after init.
SearchSpace trainer_space(const TrainerConfig& config);

// The agents' operations, each in its agent's file: the agents of one
// network in the pool (nas, random, fixed; agent_pool.cpp), grow
// (grow_update.cpp) and the race (race_update.cpp).
extern const AgentOps kNasOps;
extern const AgentOps kRandomOps;
extern const AgentOps kFixedOps;
extern const AgentOps kGrowOps;
extern const AgentOps kRaceOps;
extern const AgentCheckpointOps kPoolCheckpointOps;  // nas, random and fixed alike
extern const AgentCheckpointOps kGrowCheckpointOps;
extern const AgentCheckpointOps kRaceCheckpointOps;

}  // namespace nasdqn
