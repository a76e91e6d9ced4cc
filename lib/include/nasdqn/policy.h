// Running a trained network in a controller: a greedy policy over one
// Q-network, its serialized form (the policy blob) and greedy evaluation.
//
// A Policy is the inference half of the trainer: it maps an observation
// (cos theta, sin theta, omega) to the greedy action, argmax_a Q(s, a) with
// ties to the lowest index, and to the three Q-values. It runs the training
// code's own forward pass (mlp_forward, batch 1, exactly as
// dqn_select_action and trainer_q_values do), so its Q-values are the
// trainer's bit for bit. Two phases again: an init that validates and
// returns a Status, then policy_act / policy_q_values, which cannot fail,
// never allocate and do the same work on every call. Readings from a real
// sensor go through policy_act_checked, which refuses an observation the
// plant cannot produce and answers the zero-torque action.
//
// Memory is the caller's. From a blob the parameters are copied into the
// storage block (policy_storage_bytes); from parameters the caller keeps in
// flash (a generated header, see `nasdqn export --format header`) only the
// scratch is needed (policy_scratch_bytes). Storage must be aligned for
// float (kPolicyStorageAlignment).
//
// Policy blob, version 2 (integers little-endian, floats as IEEE bits):
//   offset  0  8 bytes  magic "NDQNPLCY"
//           8  u32      format version (kPolicyBlobVersion)
//          12  u16      layers L       (1..kMaxHiddenLayers)
//          14  u16      units U        (1..kMaxUnits)
//          16  u8       activation     (0 relu, 1 tanh, 2 leaky_relu)
//          17  u8       plant          (PlantKind in the low 4 bits: 0 pendulum,
//                       1 cartpole, 2 mountaincar, 3 acrobot, 4 external;
//                       the high 4 bits are the safe action of an external
//                       plant, 0 for a built-in one, whose own it is)
//          18  u8       observation size k (the network's inputs, 1..8)
//          19  u8       action count   (the network's outputs, 1..8; a built-in
//                       plant's sizes must be its own)
//          20  u32      parameter count n (must equal param_count(arch))
//          24  2k x u32 the observation box: k lower bounds, k upper bounds
//                       (float bits; +-Inf for an unbounded component)
//     24 + 8k  n x u32  the parameters, float bit patterns, in mlp.h's layout
//  24+8k+4n   u32      CRC-32 (nasdqn::crc32) of every byte before it
// Total policy_blob_size(arch) = 28 + 8k + 4n bytes. Loading checks the
// frame, the version, the architecture, the plant and its sizes, the count,
// the exact length, the CRC, the box and that every parameter is finite
// before it writes anything: a refused blob leaves the Policy and the
// storage untouched. Version 1 (no plant, pendulum sizes only) is refused
// by name.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/mlp.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/plant.h"
#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace nasdqn {

constexpr std::uint32_t kPolicyBlobVersion = 2;
constexpr std::size_t kPolicyBlobHeaderBytes = 24;
constexpr std::size_t kPolicyStorageAlignment = alignof(float);

// The fixed greedy evaluation of the app and its report (`nasdqn evaluate`,
// the greedy_mean column): 100 episodes whose initial states come from
// rng_for_stream(kEvaluationSeed, RngStream::kEvaluation). One seed for
// every run, so every agent and seed is judged on the same 100 states, and
// a stream no training run draws from.
constexpr std::uint64_t kEvaluationSeed = 1;
constexpr std::uint32_t kEvaluationEpisodes = 100;

// --- what a valid observation is -----------------------------------------
//
// The network was trained on observations the plant produced: cos and sin of
// an angle, and an angular velocity the pendulum saturates at max_speed. A
// reading outside that box (a NaN from a failed sensor fusion, an Inf from a
// division by a zero interval, omega in degrees, an unscaled ADC count) is
// not something the network ever saw: its greedy action is arbitrary (a NaN
// cos theta gives action 0, full negative torque). policy_act_checked refuses
// such a reading with kInvalidObservation and answers kSafeAction instead.
//
// An observation (c, s, w) is valid when every value is finite and
//   -1 - tolerance <= c, s <= 1 + tolerance,
//   -(max_speed + tolerance) <= w <= max_speed + tolerance,
// the bounds computed in float exactly as written. cos^2 + sin^2 is not
// checked: inside the box every input is bounded, so the forward pass stays
// finite whatever the pair's norm, and how far the norm may drift depends on
// the caller's estimator (separately filtered cos and sin, a normalised
// accelerometer vector), which the library cannot know; a unit error or a
// dead sensor already lands outside the box.

// Absolute slack on every bound, in the observation's units. A reading the
// plant produced but a sensor-fusion step rounded in float (cos and sin from
// an atan2 or a normalised vector, a rate from a filtered gyro) can exceed
// the exact bound by a few ulps (1.2e-7 at 1.0, 9.5e-7 at 8.0), and a
// reading quantised by a 12-bit converter by one step (2.4e-4 of full
// scale). 1e-3 covers both with a margin of four and is still far below any
// unit or scaling error (degrees are 57x radians). A noisier sensor sets its
// own tolerance (policy_set_observation_limits).
constexpr float kObservationTolerance = 1e-3f;

// The action answered for a refused observation of the pendulum: a = 1 is
// tau = (a - 1) tau_max = 0, zero torque, the one action that adds no
// energy to the plant. Another plant's is its description's safe_action
// (policy_safe_action).
constexpr std::uint32_t kSafeAction = 1;

// The Q-values a refused call writes: a quiet NaN's bits, the same on every
// target, so that no refused Q-value compares equal to a real one.
constexpr std::uint32_t kRefusedQBits = 0x7FC00000u;

struct ObservationLimits {
  float max_speed = PendulumConfig{}.max_speed;  // rad/s, > 0: the plant's omega saturation
  float tolerance = kObservationTolerance;       // > 0, absolute slack on every bound
};

// The limits of a plant configuration: its max_speed, the default tolerance.
constexpr ObservationLimits observation_limits_for(const PendulumConfig& env) {
  return ObservationLimits{env.max_speed, kObservationTolerance};
}

// Both values finite and > 0 (kNonFinite, kInvalidArgument), and the bounds
// max_speed + tolerance and 1 + tolerance finite, so that no bound can let
// an Inf through.
Status observation_limits_validate(const ObservationLimits& limits);

// ok, or kInvalidObservation with the reason (non-finite, omega, cos/sin).
// Reads 3 floats; a handful of comparisons.
Status observation_check(const ObservationLimits& limits, const float* observation);

// A plant's observation box as a policy checks it (the blob's box).
struct ObservationBox {
  float low[kMaxObservationSize] = {};
  float high[kMaxObservationSize] = {};
};

// The box of a plant configuration (plant_spec's observation bounds).
ObservationBox observation_box_of(const PlantConfig& plant);

struct Policy {
  // arch + parameters. The parameters are only ever read (mlp_forward takes
  // the view by const reference); they may live in read-only memory.
  MlpView net;
  float* scratch_a = nullptr;  // units floats each: the batch-1 activations
  float* scratch_b = nullptr;
  // The plant the network was trained on, and what policy_act_checked
  // accepts; the unchecked calls ignore both. The pendulum's bounds are
  // `limits` (cos, sin within 1, omega within max_speed); any other plant's
  // are `box`, each bound widened by limits.tolerance.
  PlantKind plant = PlantKind::kPendulum;
  ObservationLimits limits;
  ObservationBox box;
  std::uint32_t safe_action = kSafeAction;  // what a refused reading gets (the plant's safe_action)
};

// Bytes for policy_init_from_blob: the parameters plus 2 x units floats of
// scratch. (param_count(arch) + 2 * units) * sizeof(float).
constexpr std::size_t policy_storage_bytes(const ArchConfig& arch) {
  return (param_count(arch) + 2u * static_cast<std::size_t>(arch.units)) * sizeof(float);
}

// Bytes for policy_init over external parameters: the scratch only.
constexpr std::size_t policy_scratch_bytes(const ArchConfig& arch) {
  return 2u * static_cast<std::size_t>(arch.units) * sizeof(float);
}

// A policy over parameters the caller keeps (flash, a trainer's network):
// `params` must hold `param_count` == param_count(arch) finite floats and
// outlive the policy; `scratch` at least policy_scratch_bytes(arch) bytes.
// `plant` is the plant it was trained on (its box is what
// policy_act_checked accepts; the network's sizes must be its sizes) and
// `limits` (validated) the pendulum's bounds and every plant's tolerance;
// the defaults are the paper's pendulum. Nothing is copied. On failure
// *policy is unchanged.
Status policy_init(Policy* policy, const ArchConfig& arch, const float* params, std::size_t param_count,
                   void* scratch, std::size_t scratch_bytes, const ObservationLimits& limits = ObservationLimits{},
                   const PlantConfig& plant = PlantConfig{});

// The action policy_act_checked answers when it refuses: the policy's
// plant's safe_action (kSafeAction for the pendulum).
std::uint32_t policy_safe_action(const Policy& policy);

// Replaces the limits of an initialised policy (a plant with another
// max_speed, a noisier sensor); on failure they stay as they were.
Status policy_set_observation_limits(Policy& policy, const ObservationLimits& limits);

// Greedy action of one observation (3 floats): argmax_action of the
// Q-values. Constant work: one batch-1 forward pass and a 3-way argmax.
// Unchecked: the observation must be valid (observation_check), which is the
// caller's responsibility; the training and evaluation loops feed the
// plant's own observations here.
std::uint32_t policy_act(Policy& policy, const float* observation);

// The Q-values (3 floats) of one observation; returns the greedy action.
// Unchecked, like policy_act.
std::uint32_t policy_q_values(Policy& policy, const float* observation, float* q_out);

// The entry point for readings from outside: observation_check against
// policy.limits, then exactly policy_q_values (same bits, same action).
// q_out (3 floats) may be null. Errors: kInvalidArgument (observation or
// action null), kFailedPrecondition (policy not initialised),
// kInvalidObservation. On every error *action (when action is not null) is
// policy_safe_action (kSafeAction for the pendulum) and q_out (when not
// null) holds one kRefusedQBits NaN per action,
// so a caller that ignores the status neither drives the plant nor reads
// Q-values that look real.
Status policy_act_checked(Policy& policy, const float* observation, std::uint32_t* action, float* q_out);

// --- the policy blob ------------------------------------------------------

// Exact bytes of the blob of a network with this architecture:
// 28 + 8 x inputs + 4n.
constexpr std::size_t policy_blob_size(const ArchConfig& arch) {
  return kPolicyBlobHeaderBytes + 8u * static_cast<std::size_t>(arch.inputs) + param_count(arch) * 4u + 4u;
}

// Serializes a network trained on `plant` (e.g. a trainer's online network
// and its config.plant; the pendulum by default) with the plant's box.
// kInvalidArgument when the network's sizes are not the plant's,
// kBufferTooSmall when capacity < policy_blob_size(net.arch), kNonFinite
// when a parameter is NaN or Inf; nothing is written on failure. *written
// receives the size.
Status policy_blob_save(const MlpView& net, std::uint8_t* out, std::size_t capacity, std::size_t* written,
                        const PlantConfig& plant = PlantConfig{});

// A policy's network with its own plant and box: a policy loaded from a
// blob saves to the same bytes. Errors as policy_blob_save's.
Status policy_save(const Policy& policy, std::uint8_t* out, std::size_t capacity, std::size_t* written);

// Validates a whole blob (see the format above) and reports its
// architecture, e.g. to size the storage before policy_init_from_blob.
Status policy_blob_arch(const std::uint8_t* bytes, std::size_t size, ArchConfig* arch);

// Validates a whole blob and reports the plant it was trained on.
Status policy_blob_plant(const std::uint8_t* bytes, std::size_t size, PlantKind* plant);

// Validates the blob, then copies its parameters into `storage` (at least
// policy_storage_bytes of the blob's architecture, float-aligned) and
// carves the scratch after them. A bad or truncated blob, or storage that
// is too small, is refused with *policy and the storage unchanged.
// `limits` as for policy_init.
Status policy_init_from_blob(Policy* policy, const std::uint8_t* bytes, std::size_t size, void* storage,
                             std::size_t storage_bytes, const ObservationLimits& limits = ObservationLimits{});

// --- greedy evaluation ----------------------------------------------------

// Return statistics accumulated episode by episode in float: Welford's
// update (count, mean, m2) in episode order, min and max. Population std.
struct ReturnStats {
  std::uint32_t count = 0;
  float mean = 0.0f;
  float m2 = 0.0f;   // sum of squared deviations from the running mean
  float min = 0.0f;
  float max = 0.0f;
};

// n += 1; d = x - mean; mean += d / n; m2 += d * (x - mean); min, max.
void return_stats_add(ReturnStats& stats, float episode_return);

// sqrt(m2 / count) with the library's sqrt; 0 for count 0.
float return_stats_std(const ReturnStats& stats);

// One greedy episode of the plant from `initial` (its t is ignored: the
// episode runs until the plant terminates or its horizon truncates): the sum
// of the rewards in step order, as the trainer sums G.
float policy_rollout(Policy& policy, const PlantConfig& plant, PlantState initial);

// `episodes` greedy rollouts (epsilon = 0): episode e starts from the e-th
// plant_reset(plant, initial_rng) draw. Deterministic, no allocation.
// Fails (and draws nothing) for an invalid plant, an external plant (the
// library cannot step it), a policy whose sizes are not the plant's, episodes == 0 or an uninitialised policy.
Status policy_evaluate(Policy& policy, const PlantConfig& plant, Rng& initial_rng, std::uint32_t episodes,
                       ReturnStats* out);

}  // namespace nasdqn
