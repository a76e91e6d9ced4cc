// The architecture search space C: a list of configurations with stable
// indices. It is data, not code: the paper's 27-configuration space is one
// instance, and an integrator can define a smaller one (for a
// microcontroller) from which the trainer's memory follows at init.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/status.h"

namespace nasdqn {

constexpr std::uint16_t kMaxSearchSpace = 64;

struct SearchSpace {
  ArchConfig configs[kMaxSearchSpace] = {};
  std::uint16_t size = 0;
};

// L x U x sigma in that nesting order: index = (li * |U| + ui) * |Sigma| + ai.
// Returns an empty space when the product exceeds kMaxSearchSpace.
constexpr SearchSpace cartesian_search_space(const std::uint16_t* layers, std::size_t n_layers,
                                             const std::uint16_t* units, std::size_t n_units,
                                             const Activation* activations,
                                             std::size_t n_activations) {
  SearchSpace space{};
  if (n_layers * n_units * n_activations > kMaxSearchSpace) return space;
  for (std::size_t li = 0; li < n_layers; ++li) {
    for (std::size_t ui = 0; ui < n_units; ++ui) {
      for (std::size_t ai = 0; ai < n_activations; ++ai) {
        ArchConfig c{};
        c.layers = layers[li];
        c.units = units[ui];
        c.activation = activations[ai];
        space.configs[space.size++] = c;
      }
    }
  }
  return space;
}

// The paper's space: L in {2,3,4}, U in {32,64,128}, sigma in {ReLU, tanh,
// LeakyReLU}; index 0 is 2x32-relu, 26 is 4x128-lrelu.
constexpr SearchSpace paper_search_space() {
  constexpr std::uint16_t kLayers[] = {2, 3, 4};
  constexpr std::uint16_t kUnits[] = {32, 64, 128};
  constexpr Activation kActs[] = {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu};
  return cartesian_search_space(kLayers, 3, kUnits, 3, kActs, 3);
}

// The paper's fixed baselines.
constexpr ArchConfig fixed_small() { return ArchConfig{2, 32, Activation::kRelu}; }
constexpr ArchConfig fixed_medium() { return ArchConfig{3, 64, Activation::kRelu}; }
constexpr ArchConfig fixed_large() { return ArchConfig{4, 128, Activation::kRelu}; }

// Capacity figures of a space: what the trainer's pool must be able to host.
constexpr std::size_t max_param_count(const SearchSpace& s) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < s.size; ++k) m = param_count(s.configs[k]) > m ? param_count(s.configs[k]) : m;
  return m;
}
// Largest single weight matrix (n_in x n_out) of any layer in the space.
constexpr std::size_t max_layer_weights(const SearchSpace& s) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < s.size; ++k) {
    for (std::size_t l = 0; l <= s.configs[k].layers; ++l) {
      const std::size_t n = layer_inputs(s.configs[k], l) * layer_outputs(s.configs[k], l);
      m = n > m ? n : m;
    }
  }
  return m;
}
constexpr std::uint16_t max_layers(const SearchSpace& s) {
  std::uint16_t m = 0;
  for (std::size_t k = 0; k < s.size; ++k) m = s.configs[k].layers > m ? s.configs[k].layers : m;
  return m;
}
constexpr std::uint16_t max_units(const SearchSpace& s) {
  std::uint16_t m = 0;
  for (std::size_t k = 0; k < s.size; ++k) m = s.configs[k].units > m ? s.configs[k].units : m;
  return m;
}

// Non-empty, every configuration valid, no shape twice.
Status search_space_validate(const SearchSpace& space);

// Index of the shape of `c` in the space (same_shape: a space's sizes are
// its plant's), or -1.
int search_space_find(const SearchSpace& space, const ArchConfig& c);

}  // namespace nasdqn
