/* nasdqn.h: the C interface of nasdqn, for C99 firmware (and C++).
 *
 * The same library as the C++ headers, behind opaque handles that live in
 * memory the caller provides: ask for the storage size, hand over a block
 * of that many bytes (a static array; any alignment, the sizes include the
 * padding to align it internally), get a handle back. Nothing here
 * allocates, throws or prints. Every function returns a status code
 * (enum nasdqn_status_code, as int); nasdqn_status_message() names it.
 * Beside each function, "Status:" lists every code it can return.
 *
 * Every pointer argument may be NULL without harm: the call then returns
 * NASDQN_INVALID_ARGUMENT (unless stated otherwise) and writes only
 * through the non-NULL output pointers its comment names. A size argument
 * must be the true size of the buffer beside it; storage sizes and blob
 * capacities may overstate (a call writes only the bytes it needs), and a
 * blob size is checked against the blob's 24-byte header before any byte
 * past the header is read. A failed init sets *out to NULL and leaves the
 * storage untouched; storage may be reused for another init, which ends
 * the previous handle.
 *
 *   Inference: a greedy policy over a trained network, from a policy blob
 *   (the parameters are copied into the storage) or from parameters kept in
 *   flash (only scratch is needed). Acting is one forward pass of the
 *   training code, so its Q-values are the trainer's bit for bit.
 *
 *   On-device training: a minimal configuration (agent, seed, episodes,
 *   interval, horizon, replay, batch, learning start, probes and the search
 *   space as three lists), two presets (the paper's setup and the
 *   microcontroller profile of nasdqn/mcu_profile.h), then step.
 *
 * Example (error handling elided):
 *
 *   static unsigned char storage[8192];
 *   nasdqn_policy* policy;
 *   size_t need;
 *   nasdqn_policy_blob_info(blob, blob_size, NULL, &need);   (need <= sizeof storage)
 *   nasdqn_policy_init_blob(storage, sizeof storage, blob, blob_size, &policy);
 *   uint32_t action;
 *   nasdqn_policy_act(policy, observation, &action, NULL);
 */
#ifndef NASDQN_NASDQN_H
#define NASDQN_NASDQN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The values of nasdqn::StatusCode (nasdqn/status.h). */
enum nasdqn_status_code {
  NASDQN_OK = 0,
  NASDQN_INVALID_ARGUMENT = 1,   /* a value out of its documented range, or a NULL pointer */
  NASDQN_NON_FINITE = 2,         /* NaN or Inf where a finite number is required */
  NASDQN_CAPACITY_EXCEEDED = 3,  /* a request larger than a fixed capacity */
  NASDQN_BUFFER_TOO_SMALL = 4,   /* caller-provided storage is smaller than required */
  NASDQN_CORRUPT_DATA = 5,       /* a blob failed validation */
  NASDQN_VERSION_MISMATCH = 6,   /* a blob of another format version */
  NASDQN_FAILED_PRECONDITION = 7, /* e.g. stepping a trainer that has finished */
  NASDQN_INVALID_OBSERVATION = 8, /* a sensor reading the plant cannot produce (see nasdqn_policy_act) */
  NASDQN_DIVERGED = 9             /* training met a NaN or Inf and stopped (see nasdqn_trainer_step) */
};

/* The action a refused observation gets: a = 1, torque (a - 1) tau_max = 0. */
#define NASDQN_SAFE_ACTION 1u

/* A static description of a status code ("ok", "invalid argument: ...");
 * never NULL, also for unknown codes ("unknown nasdqn status code"). */
const char* nasdqn_status_message(int code);

/* --- architectures ------------------------------------------------------ */

enum nasdqn_activation { NASDQN_RELU = 0, NASDQN_TANH = 1, NASDQN_LEAKY_RELU = 2 };

/* L hidden layers (1..8) of U units (1..1024) with one activation, between
 * the 3 observations and the 3 actions' Q-values. */
typedef struct nasdqn_arch {
  uint16_t layers;
  uint16_t units;
  uint8_t activation; /* enum nasdqn_activation */
} nasdqn_arch;

/* Floats of a network's parameters (the layout of nasdqn/mlp.h).
 * Status: OK; INVALID_ARGUMENT (NULL, or arch out of range). */
int nasdqn_param_count(const nasdqn_arch* arch, size_t* count);

/* --- inference ---------------------------------------------------------- */

typedef struct nasdqn_policy nasdqn_policy;

/* Greedy evaluation: mean, population std, min and max of the episode
 * returns (nasdqn::policy_evaluate). */
typedef struct nasdqn_eval_result {
  uint32_t episodes;
  float mean;
  float std;
  float min;
  float max;
} nasdqn_eval_result;

/* Storage for nasdqn_policy_init_blob of a network of this architecture
 * (handle + parameters + 2 x units floats of scratch + alignment padding).
 * Status: OK; INVALID_ARGUMENT (NULL, or arch out of range). */
int nasdqn_policy_storage_bytes(const nasdqn_arch* arch, size_t* bytes);

/* Storage for nasdqn_policy_init_flash (handle + scratch + padding).
 * Status: OK; INVALID_ARGUMENT (NULL, or arch out of range). */
int nasdqn_policy_flash_storage_bytes(const nasdqn_arch* arch, size_t* bytes);

/* Validates a policy blob completely (format in nasdqn/policy.h) and
 * reports its architecture and the storage nasdqn_policy_init_blob needs.
 * Either output may be NULL; nothing is written on failure.
 * Status: OK; INVALID_ARGUMENT (blob NULL); CORRUPT_DATA (truncated, bad
 * magic, architecture or count, trailing bytes, CRC, reserved bytes);
 * VERSION_MISMATCH (another format version); NON_FINITE (a parameter is
 * NaN or Inf). */
int nasdqn_policy_blob_info(const uint8_t* blob, size_t blob_size, nasdqn_arch* arch, size_t* storage_bytes);

/* A policy with its own copy of the blob's parameters, limits of the paper's
 * pendulum (see nasdqn_policy_act). Storage may have any alignment.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer); BUFFER_TOO_SMALL; and
 * every error of nasdqn_policy_blob_info, which takes precedence over
 * BUFFER_TOO_SMALL. */
int nasdqn_policy_init_blob(void* storage, size_t storage_bytes, const uint8_t* blob, size_t blob_size,
                            nasdqn_policy** out);

/* A policy over `param_count` parameters the caller keeps (flash, a
 * generated header); they must stay valid and unchanged while the policy is
 * used, and are only read. Only scratch comes from `storage`.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer, arch out of range, params
 * not aligned for float, param_count != nasdqn_param_count); BUFFER_TOO_SMALL;
 * NON_FINITE (a parameter is NaN or Inf). */
int nasdqn_policy_init_flash(void* storage, size_t storage_bytes, const nasdqn_arch* arch, const float* params,
                             size_t param_count, nasdqn_policy** out);

/* The greedy action (argmax Q, ties to the lowest index) for one observation
 * (cos theta, sin theta, omega); q_out (3 floats) may be NULL.
 *
 * The observation is checked first: it is refused when a value is NaN or
 * Inf, |omega| > max_speed + tolerance, or cos or sin theta lies outside
 * [-1 - tolerance, 1 + tolerance] (cos^2 + sin^2 is not checked; the reasons
 * are in nasdqn/policy.h). The limits default to the paper's pendulum,
 * max_speed 8 rad/s, tolerance 1e-3 (float rounding of a sensor-fusion
 * step, one step of a 12-bit converter, with a margin);
 * nasdqn_policy_set_observation_limits changes them. A valid observation
 * gets exactly the unchecked forward pass: the trainer's Q-values bit for
 * bit.
 *
 * A policy of another plant (nasdqn_policy_plant) takes that plant's
 * observation (CartPole: x, x_dot, theta, theta_dot; q_out 2 floats) and
 * checks it against the box its blob records, each bound widened by the
 * tolerance; the max_speed of the limits applies to the pendulum only.
 *
 * On every failure *action (when action is not NULL) is NASDQN_SAFE_ACTION
 * (zero torque; CartPole's safe action is 0, by convention, as no push adds
 * no energy), and q_out (when not NULL) holds one quiet NaN per action
 * (bits 0x7FC00000): a loop that ignores the status still commands no
 * torque and cannot mistake the Q-values for real ones.
 * Status: OK; INVALID_ARGUMENT (policy, observation or action NULL);
 * INVALID_OBSERVATION. */
int nasdqn_policy_act(nasdqn_policy* policy, const float* observation, uint32_t* action, float* q_out);

/* The plant's limits for nasdqn_policy_act: max_speed (rad/s) and tolerance
 * (absolute slack on every bound), each finite and > 0, with
 * max_speed + tolerance finite. On failure the limits stay as they were.
 * Status: OK; INVALID_ARGUMENT (policy NULL, a value <= 0); NON_FINITE (a
 * value or a bound is NaN or Inf). */
int nasdqn_policy_set_observation_limits(nasdqn_policy* policy, float max_speed, float tolerance);

/* The limits nasdqn_policy_act checks against.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer; nothing is written). */
int nasdqn_policy_observation_limits(const nasdqn_policy* policy, float* max_speed, float* tolerance);

/* The policy's architecture.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer). */
int nasdqn_policy_arch(const nasdqn_policy* policy, nasdqn_arch* arch);

/* The plant the policy was trained on (enum nasdqn_plant), so that a
 * caller refuses another plant's policy by name; *name (may be NULL) gets
 * "pendulum" or "cartpole".
 * Status: OK; INVALID_ARGUMENT (policy or plant NULL). */
int nasdqn_policy_plant(const nasdqn_policy* policy, uint32_t* plant, const char** name);

/* Writes the policy's network as a blob, exactly *written bytes. With
 * out == NULL or a capacity too small, returns NASDQN_BUFFER_TOO_SMALL,
 * writes nothing to out and sets *written to the size needed.
 * Status: OK; INVALID_ARGUMENT (policy or written NULL); BUFFER_TOO_SMALL;
 * NON_FINITE (a flash policy's parameters were changed to NaN or Inf after
 * init; nothing is written). */
int nasdqn_policy_to_blob(const nasdqn_policy* policy, uint8_t* out, size_t capacity, size_t* written);

/* `episodes` greedy rollouts on the policy's own plant with its default
 * parameters (the pendulum's horizon 200, CartPole's 500), initial
 * states from the evaluation stream of `seed` (nasdqn::policy_evaluate;
 * `nasdqn evaluate` uses seed 1). Its observations come from the simulated
 * plant, so they are not checked. Nothing is written on failure.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer, episodes == 0). */
int nasdqn_policy_evaluate(nasdqn_policy* policy, uint64_t seed, uint32_t episodes, nasdqn_eval_result* out);

/* --- on-device training ------------------------------------------------- */

enum nasdqn_agent { NASDQN_AGENT_NAS = 0, NASDQN_AGENT_RANDOM = 1, NASDQN_AGENT_FIXED = 2, NASDQN_AGENT_GROW = 3 };

/* The plants (nasdqn/plant.h): the observation size and action count a
 * trainer and a policy take are the plant's (pendulum 3 and 3, cartpole 4
 * and 2, mountaincar 2 and 3, acrobot 6 and 3). NASDQN_PLANT_EXTERNAL is a
 * plant outside the library, described by the external_* members below
 * and driven by nasdqn_trainer_act / nasdqn_trainer_tell alone
 * (nasdqn/external_plant.h). */
enum nasdqn_plant {
  NASDQN_PLANT_PENDULUM = 0,
  NASDQN_PLANT_CARTPOLE = 1,
  NASDQN_PLANT_MOUNTAINCAR = 2,
  NASDQN_PLANT_ACROBOT = 3,
  NASDQN_PLANT_EXTERNAL = 4
};

#define NASDQN_MAX_LIST 8
#define NASDQN_MAX_LADDER 8
#define NASDQN_MAX_OBSERVATIONS 8

/* Every other hyperparameter (gamma, learning rate, epsilon schedules, the
 * controller, the pendulum's physics) keeps the paper's default of the C++
 * structs. The search space is the Cartesian product of the three lists,
 * nested layers, then units, then activations (index order of
 * nasdqn::cartesian_search_space), at most 64 configurations;
 * NASDQN_AGENT_FIXED trains layers[0] x units[0] x activations[0]. */
typedef struct nasdqn_trainer_config {
  uint32_t agent;             /* enum nasdqn_agent */
  uint64_t seed;              /* master seed of every random stream */
  uint32_t total_episodes;    /* N_total, >= 1 */
  uint32_t interval_episodes; /* M, episodes between architecture updates, >= 1 */
  uint32_t horizon;           /* steps per episode, >= 1 */
  uint32_t replay_capacity;   /* transitions, 1..2^24 */
  uint32_t batch_size;        /* minibatch, 1..4096 */
  uint32_t learning_starts;   /* updates begin once the ring holds this many, <= replay_capacity */
  uint32_t probe_states;      /* Q-drift probes, 1..1024 */
  uint32_t layer_count;       /* 1..NASDQN_MAX_LIST entries of layers */
  uint16_t layers[NASDQN_MAX_LIST];
  uint32_t unit_count;        /* 1..NASDQN_MAX_LIST entries of units */
  uint16_t units[NASDQN_MAX_LIST];
  uint32_t activation_count;  /* 1..3 entries of activations */
  uint8_t activations[3];
  /* NASDQN_AGENT_GROW only (nasdqn/grow.h, nasdqn/deploy.h); ignored by the
   * other agents, so a zeroed tail is fine for them. _paper and _mcu fill
   * grow's defaults. The search-space lists above are then unused. */
  uint32_t ladder_count;                  /* 1..NASDQN_MAX_LADDER shapes, smallest first */
  nasdqn_arch ladder[NASDQN_MAX_LADDER];  /* each step exact: see grow.h */
  uint32_t grow_interval_episodes;        /* episodes between checks, >= 1 */
  uint32_t grow_eval_episodes;            /* greedy episodes per check, 1..256 */
  uint32_t grow_patience;                 /* checks without improvement, 0..16 */
  float grow_plateau_tolerance;           /* share of bound - random, [0, 1] */
  float grow_epsilon_on_growth;           /* epsilon-greedy floor after a growth, [0, 1] */
  uint32_t grow_stop_when_unhelped;       /* 0/1 */
  float deploy_smallest_within;           /* percent, [0, 100]; 0 = off */
  uint32_t deploy_best_evaluated;         /* 0/1 */
  /* The plant (enum nasdqn_plant) with its default parameters; 0, the
   * pendulum, in a zeroed tail. The horizon above is the pendulum's; a
   * CartPole keeps its 500 steps. */
  uint32_t plant;
  /* NASDQN_PLANT_EXTERNAL only (ignored for the other plants, so a zeroed
   * tail is fine for them): the plant's description. Per observation
   * d < external_observations: the box a deployed policy accepts
   * (low < high; 3.40282347e+38f for an unbounded side) and the box the
   * trainer's synthetic states are drawn from (finite); the entries past
   * the observation size must be 0. nasdqn_trainer_step does nothing on
   * such a plant, and NASDQN_AGENT_GROW refuses it. */
  uint32_t external_observations;         /* 1..NASDQN_MAX_OBSERVATIONS */
  uint32_t external_actions;              /* 2..8 */
  float external_low[NASDQN_MAX_OBSERVATIONS];
  float external_high[NASDQN_MAX_OBSERVATIONS];
  float external_probe_low[NASDQN_MAX_OBSERVATIONS];
  float external_probe_high[NASDQN_MAX_OBSERVATIONS];
  uint32_t external_safe_action;          /* answered for a refused reading, < external_actions */
  float external_reward_min;              /* per step, <= external_reward_max */
  float external_reward_max;
  uint32_t external_horizon;              /* the longest episode, steps, >= 1 */
} nasdqn_trainer_config;

/* The paper's setup: L {2,3,4} x U {32,64,128} x {relu, tanh, leaky_relu},
 * 2000 episodes, M = 200, horizon 200, replay 50,000, batch 64, learning
 * from 1,000 transitions, 64 probes. For NASDQN_AGENT_FIXED the space is the
 * paper's medium baseline 3x64-relu alone; NASDQN_AGENT_GROW climbs
 * 2x32 -> 2x64 -> 3x64 -> 3x128 -> 4x128 (ReLU). About 2.9 MB of storage.
 * Status: OK; INVALID_ARGUMENT (config NULL, agent unknown; *config is
 * untouched). */
int nasdqn_trainer_config_paper(nasdqn_trainer_config* config, uint32_t agent);

/* The microcontroller profile (nasdqn/mcu_profile.h): L {1,2} x U {8,16,32}
 * x the 3 activations, replay 1,500, batch 32, learning from 256
 * transitions, 16 probes, otherwise as the paper; FIXED trains 2x16-relu,
 * GROW climbs 1x8 -> 1x16 -> 2x16 -> 2x32 (ReLU). About 98 KB of storage
 * (GROW: 107 KB, kMcuGrowStorageBytes).
 * Status: OK; INVALID_ARGUMENT (config NULL, agent unknown; *config is
 * untouched). */
int nasdqn_trainer_config_mcu(nasdqn_trainer_config* config, uint32_t agent);

/* Validates a configuration; *message (may be NULL) receives the library's
 * static explanation ("dqn.learning_starts must be <= ...") or "ok".
 * Status: OK; INVALID_ARGUMENT (config NULL, a value out of range);
 * NON_FINITE (a float field NaN or Inf); CAPACITY_EXCEEDED (more than 64
 * configurations). */
int nasdqn_trainer_config_check(const nasdqn_trainer_config* config, const char** message);

typedef struct nasdqn_trainer nasdqn_trainer;

/* Storage for nasdqn_trainer_init: the trainer's state, its memory block
 * (nasdqn::trainer_storage_bytes) and alignment padding.
 * Status: OK; INVALID_ARGUMENT (bytes NULL); every error of
 * nasdqn_trainer_config_check. */
int nasdqn_trainer_storage_bytes(const nasdqn_trainer_config* config, size_t* bytes);

/* Validates the configuration and starts Algorithm 1 in `storage` (any
 * alignment). The configuration is copied; it need not outlive the call.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer); BUFFER_TOO_SMALL; every
 * error of nasdqn_trainer_config_check, which takes precedence. */
int nasdqn_trainer_init(void* storage, size_t storage_bytes, const nasdqn_trainer_config* config,
                        nasdqn_trainer** out);

/* One environment step (with its minibatch update, and the architecture
 * update when one falls due). *episode_ended (may be NULL) is 1 when the
 * step ended an episode. NASDQN_FAILED_PRECONDITION once all episodes are
 * done and on NASDQN_PLANT_EXTERNAL, which only act and tell step (nothing
 * happens then), so `while (nasdqn_trainer_step(t, 0) == 0)`
 * trains to the end. *episode_ended is 0 after every call that did not end
 * an episode, failed calls included. NASDQN_DIVERGED from the step whose
 * update or parameter scan met the first NaN or Inf (nasdqn::trainer_step)
 * and on every call after it: the trainer does nothing more, its networks
 * must not be deployed, and progress says where it happened.
 * Status: OK; INVALID_ARGUMENT (trainer NULL); FAILED_PRECONDITION;
 * DIVERGED. */
int nasdqn_trainer_step(nasdqn_trainer* trainer, int* episode_ended);

/* The learner asked and told, for a plant the caller steps (a rig behind
 * its sensors, a simulator of its own): nasdqn_trainer_act answers the
 * epsilon-greedy action for an observation of `observation_size` floats
 * (the plant's observation size: 3 for the pendulum), and
 * nasdqn_trainer_tell hands the trainer what the plant did with it: the
 * reward, the next observation, whether the episode ended in a terminal
 * state (terminated, no bootstrap) or was cut by a time limit (truncated).
 * The tell stores the transition, runs the minibatch update and, when the
 * episode ended, the interval bookkeeping and the architecture update
 * (nasdqn::trainer_act / trainer_tell). One act, then one tell; a run is
 * driven either this way or by nasdqn_trainer_step, not both.
 * nasdqn_trainer_act writes NASDQN_SAFE_ACTION to *action (when not NULL)
 * on every failure. terminated and truncated must be 0 or 1. Every refused
 * call leaves the trainer as it was. *episode_ended as for
 * nasdqn_trainer_step.
 * Status: OK; INVALID_ARGUMENT (a NULL pointer, a wrong observation size,
 * a flag other than 0 or 1); NON_FINITE (a NaN or Inf reward or
 * observation value); FAILED_PRECONDITION (a tell without an act, an act
 * awaiting its tell, all episodes done); DIVERGED (from the tell whose
 * update met the first NaN or Inf, and on every call after it). */
int nasdqn_trainer_act(nasdqn_trainer* trainer, const float* observation, uint32_t observation_size,
                       uint32_t* action);
int nasdqn_trainer_tell(nasdqn_trainer* trainer, float reward, const float* next_observation,
                        uint32_t observation_size, int terminated, int truncated, int* episode_ended);

typedef struct nasdqn_trainer_progress {
  uint32_t episodes_done;   /* completed episodes */
  uint32_t total_episodes;
  int finished;             /* episodes_done == total_episodes */
  float last_return;        /* return of the last completed episode (0 before the first) */
  uint64_t total_steps;
  uint32_t arch_updates;    /* architecture updates so far */
  uint32_t switches;        /* of which changed the architecture */
  nasdqn_arch arch;         /* configuration being trained */
  uint32_t diverged_episode; /* 0, or the episode (1-based) in which training diverged */
} nasdqn_trainer_progress;

/* Status: OK; INVALID_ARGUMENT (a NULL pointer). */
int nasdqn_trainer_progress_get(const nasdqn_trainer* trainer, nasdqn_trainer_progress* out);

/* Q-values (one float per action of the trainer's plant: 3 for the
 * pendulum, 2 for the cartpole) for one observation of the network a
 * deployment would get now: nasdqn::trainer_trained_network, the same
 * network that nasdqn_trainer_policy_blob exports. The observation is
 * checked as by nasdqn_policy_act against the trainer's own plant (the
 * pendulum's max_speed, the cartpole's box; tolerance 1e-3); on every
 * failure q_out (when not NULL) holds one quiet NaN per action (bits
 * 0x7FC00000).
 * Status: OK; INVALID_ARGUMENT (a NULL pointer); INVALID_OBSERVATION. */
int nasdqn_trainer_q_values(nasdqn_trainer* trainer, const float* observation, float* q_out);

/* The network to deploy as a policy blob (for nasdqn_policy_init_blob):
 * nasdqn::trainer_trained_network, the network the host app writes as a
 * run's policy file, byte for byte. That is the online network while
 * training, except (a) after Algorithm 1's update following the final
 * episode switched, when the online network is a freshly transferred one
 * that never trained and this exports the network it replaced, and (b)
 * for GROW with deploy_smallest_within or deploy_best_evaluated, when it
 * exports the kept network that rule picks. With out == NULL or a capacity
 * too small, returns NASDQN_BUFFER_TOO_SMALL and sets *written to the size
 * needed; as nasdqn_policy_to_blob, nothing else is written to out.
 * Status: OK; INVALID_ARGUMENT (trainer or written NULL); BUFFER_TOO_SMALL;
 * NON_FINITE (training diverged to a NaN or Inf parameter; nothing is
 * written). */
int nasdqn_trainer_policy_blob(const nasdqn_trainer* trainer, uint8_t* out, size_t capacity, size_t* written);

#ifdef __cplusplus
}
#endif

#endif /* NASDQN_NASDQN_H */
