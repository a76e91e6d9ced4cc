// An architecture c = (L, U, sigma): L hidden layers of U units each with
// activation sigma (paper, section 2.2), between the plant's observation
// (`inputs` values) and a linear output of one Q-value per action
// (`outputs`). The search is over (L, U, sigma); the plant fixes inputs and
// outputs (the trainer sets them from its plant's description), and they
// default to the paper's pendulum: 3 observations, 3 actions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/pendulum.h"
#include "nasdqn/plant.h"
#include "nasdqn/status.h"

namespace nasdqn {

enum class Activation : std::uint8_t {
  kRelu = 0,
  kTanh = 1,
  kLeakyRelu = 2,  // slope 0.01 for negative inputs
};

constexpr int kActivationCount = 3;

// Hard upper bounds of the library's fixed-size records (decision records,
// layer tables). They bound what a search space may contain; the memory a
// trainer actually takes follows from the search space it is given.
constexpr std::uint16_t kMaxHiddenLayers = 8;
constexpr std::uint16_t kMaxUnits = 1024;

struct ArchConfig {
  std::uint16_t layers = 3;   // L, hidden layers, 1..kMaxHiddenLayers
  std::uint16_t units = 64;   // U, units per hidden layer, 1..kMaxUnits
  Activation activation = Activation::kRelu;
  std::uint8_t inputs = static_cast<std::uint8_t>(kObservationSize);  // 1..kMaxObservationSize
  std::uint8_t outputs = static_cast<std::uint8_t>(kActionCount);     // 1..kMaxActionCount
};

// The same (L, U, sigma), whatever the plant's sizes.
constexpr bool same_shape(const ArchConfig& a, const ArchConfig& b) {
  return a.layers == b.layers && a.units == b.units && a.activation == b.activation;
}
// The same network: the same shape between the same sizes.
constexpr bool operator==(const ArchConfig& a, const ArchConfig& b) {
  return same_shape(a, b) && a.inputs == b.inputs && a.outputs == b.outputs;
}
constexpr bool operator!=(const ArchConfig& a, const ArchConfig& b) { return !(a == b); }

// The shape of `c` between a plant's observation and action sizes.
constexpr ArchConfig arch_for_sizes(ArchConfig c, std::uint32_t observation_size, std::uint32_t action_count) {
  c.inputs = static_cast<std::uint8_t>(observation_size);
  c.outputs = static_cast<std::uint8_t>(action_count);
  return c;
}

// Input/output width of layer `index` (0-based, 0..L): hidden layers first,
// the output layer last.
constexpr std::size_t layer_inputs(const ArchConfig& c, std::size_t index) {
  return index == 0 ? static_cast<std::size_t>(c.inputs) : c.units;
}
constexpr std::size_t layer_outputs(const ArchConfig& c, std::size_t index) {
  return index == c.layers ? static_cast<std::size_t>(c.outputs) : c.units;
}

// Parameters of one layer: W (n_in x n_out, row-major by input) then b.
constexpr std::size_t layer_param_count(const ArchConfig& c, std::size_t index) {
  return layer_inputs(c, index) * layer_outputs(c, index) + layer_outputs(c, index);
}

// Offset of layer `index` in the flat parameter array.
constexpr std::size_t layer_param_offset(const ArchConfig& c, std::size_t index) {
  std::size_t offset = 0;
  for (std::size_t l = 0; l < index; ++l) offset += layer_param_count(c, l);
  return offset;
}

constexpr std::size_t param_count(const ArchConfig& c) {
  return layer_param_offset(c, static_cast<std::size_t>(c.layers) + 1u);
}

// Cost of one action: the multiply-accumulates of one forward pass,
// sum over layers of n_in x n_out (biases and activations not counted). It
// depends on the shape only, not on the compiler or the target, so it is the
// library's figure for comparing what networks cost per action; measured
// instructions on a target (tools/act-cost) sit beside it in the reports.
constexpr std::size_t arch_macs(const ArchConfig& c) {
  std::size_t macs = 0;
  for (std::size_t l = 0; l <= c.layers; ++l) macs += layer_inputs(c, l) * layer_outputs(c, l);
  return macs;
}

// Checks layers, units, activation, inputs and outputs against the bounds
// above.
Status arch_validate(const ArchConfig& c);

// "relu", "tanh", "leaky_relu".
const char* activation_name(Activation a);

// Writes "3x64-relu" (the shape; not the sizes) (NUL-terminated, truncated to capacity) and returns the
// number of characters written. Buffers of 24 bytes always suffice.
std::size_t arch_name(const ArchConfig& c, char* out, std::size_t capacity);

}  // namespace nasdqn
