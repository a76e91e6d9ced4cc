#include "nasdqn/arch.h"

namespace nasdqn {

Status arch_validate(const ArchConfig& c) {
  if (c.layers < 1 || c.layers > kMaxHiddenLayers) {
    return make_error(StatusCode::kInvalidArgument, "arch.layers must be in 1..8");
  }
  if (c.units < 1 || c.units > kMaxUnits) {
    return make_error(StatusCode::kInvalidArgument, "arch.units must be in 1..1024");
  }
  if (static_cast<int>(c.activation) >= kActivationCount) {
    return make_error(StatusCode::kInvalidArgument, "arch.activation is not relu, tanh or leaky_relu");
  }
  if (c.inputs < 1u || c.inputs > kMaxObservationSize) {
    return make_error(StatusCode::kInvalidArgument, "arch.inputs must be in 1..8 (the plant's observation size)");
  }
  if (c.outputs < 1u || c.outputs > kMaxActionCount) {
    return make_error(StatusCode::kInvalidArgument, "arch.outputs must be in 1..8 (the plant's action count)");
  }
  return ok_status();
}

const char* activation_name(Activation a) {
  switch (a) {
    case Activation::kRelu: return "relu";
    case Activation::kTanh: return "tanh";
    case Activation::kLeakyRelu: return "leaky_relu";
  }
  return "unknown";  // GCOVR_EXCL_LINE: the switch above covers every value
}

namespace {
std::size_t append(char* out, std::size_t capacity, std::size_t at, const char* text) {
  while (*text != '\0' && at + 1 < capacity) out[at++] = *text++;
  if (capacity > 0) out[at < capacity ? at : capacity - 1] = '\0';
  return at;
}

std::size_t append_uint(char* out, std::size_t capacity, std::size_t at, unsigned value) {
  char digits[12];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u && n < 11);
  char text[12];
  for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
  text[n] = '\0';
  return append(out, capacity, at, text);
}
}  // namespace

std::size_t arch_name(const ArchConfig& c, char* out, std::size_t capacity) {
  if (capacity == 0) return 0;
  std::size_t at = 0;
  out[0] = '\0';
  at = append_uint(out, capacity, at, c.layers);
  at = append(out, capacity, at, "x");
  at = append_uint(out, capacity, at, c.units);
  at = append(out, capacity, at, "-");
  const char* short_name = c.activation == Activation::kRelu   ? "relu"
                           : c.activation == Activation::kTanh ? "tanh"
                                                               : "lrelu";
  at = append(out, capacity, at, short_name);
  return at;
}

}  // namespace nasdqn
