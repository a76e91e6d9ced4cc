// The NAS-DQN trainer: Algorithm 1 of the paper over one caller-owned block
// of memory.
//
// Two phases. trainer_storage_bytes() says how many bytes a configuration
// needs; trainer_init() validates every value, carves that block into the
// networks pool, replay ring and scratch buffers, and returns a Status. After
// that nothing allocates.
//
// The learner is asked and told: trainer_act() answers an action for an
// observation, trainer_tell() hands it what the plant did (reward, next
// observation, terminated, truncated); the tell stores the transition, runs
// the minibatch update and, at the end of an episode, the interval
// bookkeeping and, every M episodes, the architecture update. A controller
// whose plant is a real rig calls these two. trainer_step() is the driver for
// the built-in plant: it steps the trainer's own pendulum between the act and
// the tell, and cannot fail.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/controller.h"
#include "nasdqn/deploy.h"
#include "nasdqn/dqn.h"
#include "nasdqn/grow.h"
#include "nasdqn/mlp.h"
#include "nasdqn/plant.h"
#include "nasdqn/race.h"
#include "nasdqn/records.h"
#include "nasdqn/replay.h"
#include "nasdqn/rng.h"
#include "nasdqn/search_space.h"
#include "nasdqn/status.h"
#include "nasdqn/transfer.h"

namespace nasdqn {

enum class AgentKind : std::uint8_t {
  kNasDqn = 0,     // learned controller over `space`
  kRandomNas = 1,  // uniform controller over `space`
  kFixed = 2,      // `fixed_arch` for the whole run
  kGrow = 3,       // `grow.ladder`, one exact growth at a time (nasdqn/grow.h)
  kRace = 4,       // race.challengers + 1 candidates over `space` (nasdqn/race.h)
};
constexpr int kAgentKindCount = 5;

constexpr std::uint32_t kMaxProbeStates = 1024;

struct TrainerConfig {
  AgentKind agent = AgentKind::kNasDqn;
  ArchConfig fixed_arch = fixed_medium();  // used by kFixed only
  SearchSpace space = paper_search_space();  // used by kNasDqn / kRandomNas / kRace
  std::uint64_t seed = 1;                  // master seed of every stream
  std::uint32_t total_episodes = 2000;     // N_total
  std::uint32_t interval_episodes = 200;   // M, episodes between updates
  float prune_keep_fraction = 0.25f;       // replay kept on a switch, [0, 1]
  // Algorithm 1 checks the interval after every episode, the last one
  // included, so an architecture update (and possibly a switch to a freshly
  // transferred network) runs after the final episode. false skips that
  // last update, keeping the network that was trained for deployment.
  bool final_architecture_update = true;
  // Q drift probes: fixed states drawn once at init from the probe stream,
  // theta ~ U(-probe_theta, probe_theta), omega ~ U(-probe_omega, probe_omega).
  std::uint32_t probe_states = 64;         // 1..kMaxProbeStates
  float probe_theta = 0.5f;                // rad
  float probe_omega = 1.0f;                // rad/s
  // The built-in plant trainer_step drives, and whose sizes the networks
  // and memory take (the paper's pendulum by default).
  PlantConfig plant;
  DqnConfig dqn;
  ControllerConfig controller;
  // What a new network starts from on a switch (nasdqn/transfer.h). The
  // default, overlap, is Algorithm 1 as written.
  TransferConfig transfer;
  // The grow agent (kGrow only): its ladder, checks and tests. For kGrow
  // the trainer's space is the ladder, `interval_episodes` is replaced by
  // grow.interval_episodes, and the controller is not used.
  GrowConfig grow;
  // Which kept network a run deploys (agents that keep networks: kGrow,
  // and kRace among its final candidates).
  DeployConfig deploy;
  // The race agent (kRace only): its candidates, evaluations, nomination
  // and restart. For kRace `interval_episodes` is replaced by
  // race.interval_episodes; `transfer` gives only the distillation settings
  // of race.restart = distill.
  RaceConfig race;
  // How the race scores a candidate (cost per action beside the return).
  SelectConfig select;
};

Status trainer_config_validate(const TrainerConfig& config);

// What the trainer's memory holds, for a configuration (bytes, each rounded
// up to the arena's 64-byte alignment). `total` is what trainer_init needs.
struct TrainerFootprint {
  std::size_t networks = 0;     // 2 slots x (online + target) at max size (0 for race)
  std::size_t gradients = 0;    // gradient + transposed-weight buffers at max size
  std::size_t activations = 0;  // batch activations, deltas, minibatch
  std::size_t replay = 0;       // replay ring
  std::size_t probes = 0;       // probe states and their scratch
  std::size_t distillation = 0; // Adam moments (distilling transfer modes only)
  std::size_t optimizer = 0;    // the learner's Adam moments (dqn.optimizer = adam only)
  std::size_t kept = 0;         // grow: one network per rung, check start states
  std::size_t race = 0;         // race: K + 1 (online + target) at max size, start states
  std::size_t total = 0;        // sum of the above
  std::size_t max_params = 0;   // floats of the largest network
};

// Validates `config` and reports its memory needs.
Status trainer_footprint(const TrainerConfig& config, TrainerFootprint* out);

// Shorthand: *bytes = footprint.total.
Status trainer_storage_bytes(const TrainerConfig& config, std::size_t* bytes);

// Alignment the storage block must have.
constexpr std::size_t kStorageAlignment = 64;

// What went non-finite first when a run diverged.
enum class DivergenceKind : std::uint8_t {
  kNone = 0,
  kTdError = 1,     // a TD error of a minibatch update (dqn_learn)
  kParameters = 2,  // a parameter of a learning network, found by the scan
};

// "none", "the TD error", "the network's parameters".
const char* divergence_kind_text(DivergenceKind kind);

// The divergence event: where the first non-finite value was seen. The
// trainer stops there: trainer_step is a no-op from then on, and
// checkpoint_save refuses the trainer (its state holds the non-finite
// values; the last checkpoint saved before is the one to keep).
struct Divergence {
  DivergenceKind kind = DivergenceKind::kNone;
  std::uint32_t episode = 0;      // 1-based, the episode in progress
  std::uint32_t episode_step = 0; // its steps taken when it was seen (0: by the scan at its end)
  std::uint64_t total_step = 0;   // steps of the whole run
};

struct Trainer {
  Trainer() : grow() {}

  TrainerConfig config;
  SearchSpace space;            // effective space ({fixed_arch} for kFixed)
  Controller controller;
  TrainerFootprint footprint;

  // The pool: two slots, each an (online, target) pair at max size. The
  // active slot trains; the other receives the next architecture on a switch.
  // Not carved for kRace: online/target are then the incumbent's slot of
  // race.online/race.target.
  float* slot_params[2][2] = {};
  std::uint8_t active_slot = 0;
  std::uint16_t current = 0;    // c_current, index into `space`
  MlpView online;
  MlpView target;

  ReplayBuffer replay;
  DqnWorkspace work;
  float* probe_x = nullptr;     // probe_states * observation size
  float* probe_q_old = nullptr; // probe_states * action count
  float* probe_q_new = nullptr; // probe_states * action count
  float* probe_scratch_a = nullptr;
  float* probe_scratch_b = nullptr;
  float* distill_m = nullptr;   // max_params, distilling modes only
  float* distill_v = nullptr;
  AdamMoments adam;             // dqn.optimizer = adam only: the online network's moments

  // The agent's own state: grow's or the race's, never both (the other
  // agents use neither). Only the member of the trainer's agent is alive;
  // read it through trainer_candidate() and trainer_random_return().
  union {
    GrowState grow;  // kGrow
    RaceState race;  // kRace (the race's carve constructs it in place of grow's)
  };

  Rng env_rng, explore_rng, replay_rng, init_rng, controller_rng, distill_rng;

  PlantState plant;                  // the built-in plant trainer_step drives
  float observation[kMaxObservationSize] = {};  // the plant's observation_size in use
  float epsilon = 1.0f;              // epsilon-greedy, decays per episode
  std::uint32_t episodes_done = 0;   // completed episodes
  std::uint32_t episode_step = 0;    // steps taken in the running episode
  std::uint32_t episode_updates = 0;
  float episode_loss_sum = 0.0f;     // sum of the episode's minibatch mean losses
  Divergence divergence;             // kind kNone while the run is finite
  float episode_return = 0.0f;       // G
  std::uint64_t total_steps = 0;
  std::uint64_t total_updates = 0;
  float interval_return_sum = 0.0f;  // sum of R_interval
  std::uint32_t interval_episodes = 0;  // ep_interval
  std::uint32_t arch_updates = 0;    // k
  std::uint32_t switches = 0;
  // Set when the update after the final episode switched: the network
  // trained in the last interval (configuration previous_index) is then the
  // idle slot's online network. See trainer_trained_network().
  bool deploy_previous = false;
  // Between a trainer_act and its trainer_tell: the action the tell's
  // transition records (beside deploy_previous, in what was padding).
  bool awaiting_tell = false;
  std::uint16_t previous_index = 0;
  std::uint8_t pending_action = 0;
};

// Carves `storage` (at least trainer_storage_bytes, kStorageAlignment-aligned)
// and starts Algorithm 1: samples c_current and initialises its networks.
Status trainer_init(Trainer* trainer, const TrainerConfig& config, void* storage,
                    std::size_t storage_bytes);

bool trainer_finished(const Trainer& trainer);

// A non-finite TD error or parameter was seen (trainer.divergence says
// where); the trainer steps no further.
inline bool trainer_diverged(const Trainer& t) { return t.divergence.kind != DivergenceKind::kNone; }

// What one trainer_step or trainer_tell did, so a caller need not compare
// counters.
struct StepEvents {
  bool episode_ended = false;         // the step ended an episode (lines 15-17 ran)
  bool architecture_updated = false;  // and closed an interval: lines 19-31 ran
  bool switched = false;              // and the update switched the network
  bool diverged = false;              // the step saw the first non-finite value (trainer_diverged)
};

// Line 9 of Algorithm 1: the epsilon-greedy action for `observation`
// (observation_size floats, the plant's observation size) from the network
// being trained. The first act of an episode starts it (G = 0); within an
// episode `observation` is the next_observation of the last tell. Refused,
// with the trainer unchanged: a null pointer or an uninitialised trainer
// (kInvalidArgument / kFailedPrecondition), a finished or diverged run, an
// act that already awaits its tell (kFailedPrecondition), a wrong size
// (kInvalidArgument) and a NaN or Inf value (kNonFinite).
Status trainer_act(Trainer& trainer, const float* observation, std::uint32_t observation_size,
                   std::uint32_t* action);

// Lines 10-31: what the plant did with the action of the last trainer_act.
// `terminated`: the episode ended in a terminal state (its target does not
// bootstrap); `truncated`: it was cut by a time limit (it bootstraps when
// dqn.bootstrap_on_time_limit, Pardo et al. 2018; the paper's default treats
// it as terminal). Either ends the episode: the sink gets its record, the
// interval closes and the architecture update runs when they fall due, as
// in trainer_step, and *events (may be null) says what happened. Refused,
// with the trainer unchanged: a tell without an act (kFailedPrecondition),
// a null pointer or a wrong size (kInvalidArgument), a NaN or Inf reward or
// observation value (kNonFinite).
Status trainer_tell(Trainer& trainer, float reward, const float* next_observation,
                    std::uint32_t observation_size, bool terminated, bool truncated,
                    const TrainerSink* sink, StepEvents* events);

// One environment step of Algorithm 1 on the built-in plant: a reset when
// an episode starts, trainer_act on its observation, one plant step,
// trainer_tell of the result. A no-op once finished or diverged, on an
// external plant (which only its caller can step), and while
// an act of the caller's awaits its tell (a run is driven either by
// trainer_step or by trainer_act / trainer_tell on the caller's plant). The TD
// errors of every update are checked, the learning networks' parameters
// every dqn.finite_check_every updates and at every episode end; on the
// first non-finite value the step reports `diverged` and does nothing
// more (an episode whose end found it is still reported to the sink, but
// no interval closes). `sink` may be null.
StepEvents trainer_step(Trainer& trainer, const TrainerSink* sink);

// Steps until the episode in progress (or the next one) has ended.
void trainer_run_episode(Trainer& trainer, const TrainerSink* sink);

// Steps until total_episodes are done.
void trainer_run(Trainer& trainer, const TrainerSink* sink);

// The configuration currently trained.
inline const ArchConfig& trainer_current_arch(const Trainer& t) { return t.space.configs[t.current]; }

// Greedy Q-values of the online network for one observation (3 floats out).
void trainer_q_values(Trainer& trainer, const float* observation, float* q_out);

// The network trained in the last interval: the online network, except
// after a run whose update after the final episode switched (Algorithm 1,
// final_architecture_update = true), when the online network is a freshly
// transferred one that never trained and this returns the one it replaced.
// For grow, the online network, or the kept network that config.deploy
// picks (nasdqn/deploy.h); for race, the incumbent, or the candidate of the
// latest evaluation that config.deploy picks. This is the network to
// deploy; trainer.online is Algorithm 1's state.
MlpView trainer_trained_network(const Trainer& trainer);

// Episodes between architecture updates: M, grow.interval_episodes or
// race.interval_episodes.
std::uint32_t trainer_interval_episodes(const TrainerConfig& config);

// A network the agent keeps beside the one it acts with, from which
// config.deploy may pick: grow's best-evaluated network of each rung it
// has reached, a race's candidates.
struct TrainerCandidate {
  MlpView network;          // its shape and parameters, in the trainer's memory
  bool acting = false;      // it is the network being trained and acted with
  bool evaluated = false;   // the agent has evaluated it as it is now
  float evaluation = 0.0f;  // that evaluation: the mean greedy return from the agent's start states
};

// The kept networks: grow's in rung order, a race's in slot order; 0 for
// the agents that keep none.
std::uint32_t trainer_candidate_count(const Trainer& trainer);

// The k-th kept network (k < trainer_candidate_count), or an empty one.
TrainerCandidate trainer_candidate(const Trainer& trainer, std::uint32_t k);

// The mean return of uniformly random actions from the agent's start
// states (grow, race: the zero of config.deploy's and the tolerances'
// scale), or 0.
float trainer_random_return(const Trainer& trainer);

}  // namespace nasdqn
