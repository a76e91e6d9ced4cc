#include "nasdqn/transfer.h"

#include "checks.h"

namespace nasdqn {
namespace {

// The common rows x columns of W and the common prefix of b, from layer lf
// of `from` to layer lt of `to`.
void copy_block(const MlpView& from, std::size_t lf, const MlpView& to, std::size_t lt) {
  const std::size_t in_f = layer_inputs(from.arch, lf), out_f = layer_outputs(from.arch, lf);
  const std::size_t in_t = layer_inputs(to.arch, lt), out_t = layer_outputs(to.arch, lt);
  const std::size_t rows = in_f < in_t ? in_f : in_t;
  const std::size_t cols = out_f < out_t ? out_f : out_t;
  const float* wf = from.params + layer_param_offset(from.arch, lf);
  float* wt = to.params + layer_param_offset(to.arch, lt);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < cols; ++j) wt[i * out_t + j] = wf[i * out_f + j];
  }
  const float* bf = wf + in_f * out_f;
  float* bt = wt + in_t * out_t;
  for (std::size_t j = 0; j < cols; ++j) bt[j] = bf[j];
}

// Rows >= first_row of layer lt's W: the outgoing weights of the units that
// did not exist in the old network. Zero, so each adds exactly 0 to the sums
// of the next layer (every kernel sums inputs in ascending order, so the old
// units' partial sum is formed first and the zeros leave it unchanged).
void zero_rows_from(const MlpView& to, std::size_t lt, std::size_t first_row) {
  const std::size_t in_t = layer_inputs(to.arch, lt), out_t = layer_outputs(to.arch, lt);
  float* wt = to.params + layer_param_offset(to.arch, lt);
  for (std::size_t i = first_row; i < in_t; ++i) {
    for (std::size_t j = 0; j < out_t; ++j) wt[i * out_t + j] = 0.0f;
  }
}

// W = I, b = 0 for hidden layer lt (units x units): with ReLU inputs
// (h >= 0) the layer returns its input bit for bit.
void set_identity(const MlpView& to, std::size_t lt) {
  const std::size_t n = to.arch.units;
  float* wt = to.params + layer_param_offset(to.arch, lt);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) wt[i * n + j] = i == j ? 1.0f : 0.0f;
  }
  for (std::size_t j = 0; j < n; ++j) wt[n * n + j] = 0.0f;
}

}  // namespace

Status transfer_config_validate(const TransferConfig& c) {
  if (static_cast<int>(c.mode) >= kTransferModeCount) {
    return make_error(StatusCode::kInvalidArgument,
                      "transfer.mode must be overlap, preserve, distill or preserve+distill");
  }
  if (!is_finite(c.distill_tolerance)) return make_error(StatusCode::kNonFinite, "transfer.distill_tolerance must be finite");
  if (!(c.distill_tolerance > 0.0f && c.distill_tolerance <= 1.0f)) {
    return make_error(StatusCode::kInvalidArgument, "transfer.distill_tolerance must be in (0, 1]");
  }
  NASDQN_RETURN_IF_ERROR(check_in_range(c.distill_agreement, 0.0f, 1.0f,
                                        "transfer.distill_agreement must be finite and in [0, 1]"));
  if (c.distill_max_steps < 1u || c.distill_max_steps > 1000000u) {
    return make_error(StatusCode::kInvalidArgument, "transfer.distill_max_steps must be in 1..1000000");
  }
  if (c.distill_check_every < 1u) {
    return make_error(StatusCode::kInvalidArgument, "transfer.distill_check_every must be >= 1");
  }
  NASDQN_RETURN_IF_ERROR(check_positive(c.distill_learning_rate,
                                        "transfer.distill_learning_rate must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.distill_grad_clip, "transfer.distill_grad_clip must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.distill_box_fraction, 0.0f, 1.0f,
                                        "transfer.distill_box_fraction must be finite and in [0, 1]"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.distill_advantage_weight,
                                            "transfer.distill_advantage_weight must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.guard_max_relative_drift,
                                            "transfer.guard_max_relative_drift must be finite and >= 0"));
  return ok_status();
}

const char* transfer_mode_name(TransferMode m) {
  switch (m) {
    case TransferMode::kOverlap: return "overlap";
    case TransferMode::kPreserve: return "preserve";
    case TransferMode::kDistill: return "distill";
    case TransferMode::kPreserveDistill: return "preserve+distill";
  }
  return "unknown";  // GCOVR_EXCL_LINE: the switch above covers every value
}

bool transfer_is_exact(const ArchConfig& from, const ArchConfig& to) {
  if (from.activation != to.activation || to.units < from.units || to.layers < from.layers) return false;
  return to.layers == from.layers || from.activation == Activation::kRelu;
}

void transfer_weights(const MlpView& from, const MlpView& to) {
  const std::size_t common = from.arch.layers < to.arch.layers ? from.arch.layers : to.arch.layers;
  for (std::size_t l = 0; l < common; ++l) copy_block(from, l, to, l);
  copy_block(from, from.arch.layers, to, to.arch.layers);
}

// Why zero outgoing weights and not Net2Wider (copy a unit, divide its
// outgoing weights by the number of copies): the zeros are exact to the bit
// for every activation, since the old units' sums are formed exactly as
// before and then gain +0; a division by 2 or 3 rounds, and splitting one
// product into two changes the summation. Net2Wider's copies also receive
// identical gradients forever (same inputs, same outgoing weights), so
// nothing breaks their symmetry without added noise; the fresh random
// incoming weights kept here break it, and the zero outgoing weights start
// learning at once (their gradient is the unit's output times the delta).
bool transfer_weights_preserve(const MlpView& from, const MlpView& to) {
  if (!transfer_is_exact(from.arch, to.arch)) {
    transfer_weights(from, to);
    return false;
  }
  const std::size_t old_layers = from.arch.layers;
  const std::size_t old_units = from.arch.units;
  for (std::size_t l = 0; l < old_layers; ++l) {
    copy_block(from, l, to, l);
    if (l > 0) zero_rows_from(to, l, old_units);
  }
  for (std::size_t l = old_layers; l < to.arch.layers; ++l) set_identity(to, l);
  copy_block(from, old_layers, to, to.arch.layers);
  zero_rows_from(to, to.arch.layers, old_units);
  return true;
}

}  // namespace nasdqn
