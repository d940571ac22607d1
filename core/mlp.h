#pragma once
/// @file The multilayer perceptron every actor, critic and population member is made of:
/// float32, batched, with backprop, all parameters in one contiguous buffer.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/aligned_vector.h"
#include "core/rng.h"

namespace aerl {

/// Nonlinearity of the hidden layers.
enum class Activation : std::uint8_t { relu = 0, tanh = 1, elu = 2, leaky_relu = 3 };
/// Nonlinearity of the output layer: none, tanh, or clip to [-1, 1] (a Gaussian policy's mean
/// clipped to the action box, as PPO's deterministic action is).
enum class OutputActivation : std::uint8_t { linear = 0, tanh = 1, clip = 2 };

/// Name of an activation ("relu", ...), and its inverse; parse throws std::invalid_argument.
const char* to_string(Activation a);
/// Name of an output activation ("linear", "tanh" or "clip").
const char* to_string(OutputActivation a);
/// The activation named `name`; throws std::invalid_argument listing the accepted names.
Activation parse_activation(const std::string& name);
/// The output activation named `name`; throws std::invalid_argument listing the accepted names.
OutputActivation parse_output_activation(const std::string& name);

/// The shape of an Mlp.
struct MlpSpec {
  std::vector<int> sizes;                              ///< Input, hidden..., output widths.
  Activation hidden = Activation::relu;                ///< Hidden-layer nonlinearity.
  OutputActivation output = OutputActivation::linear;  ///< Output nonlinearity.
  /// Per hidden layer, whether a layer norm sits between its affine map and its activation; empty
  /// when no layer has one (the one form of "none", so that equal networks have equal specs).
  std::vector<bool> layer_norm;
  /// Throws std::invalid_argument naming the field unless there are ≥ 2 sizes, all ≥ 1, and
  /// layer_norm is empty or has one flag per hidden layer, one of them true.
  void validate() const;
  /// Whether layer `l` (0 the first hidden layer) is layer-normed; the output layer never is.
  [[nodiscard]] bool normed(int l) const {
    return static_cast<std::size_t>(l) < layer_norm.size() && layer_norm[l];
  }
  /// The number of parameters a network of this shape holds (computed without allocating).
  [[nodiscard]] std::size_t parameter_count() const;
  /// Whether two specs describe the same parameter layout and function.
  bool operator==(const MlpSpec&) const = default;
  /// The spec of `in` inputs, the `hidden` widths and `out` outputs, with layer norm on the
  /// hidden layers whose flag in `layer_norm` is true (one flag per hidden layer, or none).
  static MlpSpec of(int in, const std::vector<int>& hidden, int out, Activation hidden_activation,
                    OutputActivation output_activation = OutputActivation::linear,
                    const std::vector<bool>& layer_norm = {});
  /// Sets layer_norm to `flags` (one per hidden layer), or to none (empty) when no flag is true.
  void set_layer_norm(std::vector<bool> flags);
};

/// Column-major float matrix, one sample per column.
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
/// A read-only view of samples (features × batch) in caller memory.
using ConstMatrixMap = Eigen::Map<const Matrix>;
/// A writable view of samples (features × batch) in caller memory.
using MatrixMap = Eigen::Map<Matrix>;

/// A fully connected network y = f_L(W_L … f_1(W_1 x + b_1) …) acting on batches of columns.
///
/// Parameters live in one buffer, layer after layer: W (out × in, column-major), b (out), then
/// for hidden layers with layer norm its gain and bias (out each). Mutation, copying, Adam, soft
/// updates and checkpoints all act on that one span. Workspaces are kept between calls: after
/// the first call at a batch size, forward() and backward() allocate nothing.
///
/// A batch is processed in chunks of kChunkColumns samples, on up to threads() threads when there
/// is a chunk per thread and a chunk is worth a thread (kParallelWork): each
/// chunk's columns go forward and back on their own, and the parameter gradient is the sum of the
/// chunks' gradients in chunk order. The chunks depend on the batch size alone, so the results do
/// not depend on the thread count.
class Mlp {
 public:
  /// A network of shape `spec` with zero parameters; call init() or set parameters().
  explicit Mlp(MlpSpec spec);

  /// PyTorch's default initialisation: W and b ~ U(-1/√fan_in, 1/√fan_in), layer-norm gain 1 and
  /// bias 0; the output layer's W and b are then multiplied by `final_layer_scale` (ERL's 0.1).
  void init(Rng& rng, float final_layer_scale = 1.0f);
  /// Orthogonal initialisation as torch.nn.init.orthogonal_, biases 0: each weight matrix is its
  /// gain times the Q of the QR decomposition of a standard normal matrix (of its transpose when
  /// it is wider than tall), Q's columns signed by R's diagonal. Hidden layers get `hidden_gain`,
  /// the output layer `output_gain` (Stable-Baselines3's PPO: √2, then 0.01 for the policy's mean
  /// and 1 for the value).
  void init_orthogonal(Rng& rng, float hidden_gain, float output_gain);

  /// The shape.
  [[nodiscard]] const MlpSpec& spec() const { return spec_; }
  /// Input width.
  [[nodiscard]] int input_size() const { return spec_.sizes.front(); }
  /// Output width.
  [[nodiscard]] int output_size() const { return spec_.sizes.back(); }
  /// Number of affine layers.
  [[nodiscard]] int layer_count() const { return static_cast<int>(spec_.sizes.size()) - 1; }
  /// Total number of parameters.
  [[nodiscard]] std::size_t parameter_count() const { return params_.size(); }
  /// All parameters, in the layout described above.
  [[nodiscard]] std::span<float> parameters() { return params_; }
  /// All parameters, read-only.
  [[nodiscard]] std::span<const float> parameters() const { return params_; }

  /// Views of layer `l`'s parameters inside a buffer of this network's layout.
  struct LayerView {
    MatrixMap weight;                   ///< out × in.
    Eigen::Map<Eigen::VectorXf> bias;   ///< out.
    Eigen::Map<Eigen::VectorXf> gain;   ///< out, layer norm only (size 0 otherwise).
    Eigen::Map<Eigen::VectorXf> shift;  ///< out, layer norm only (size 0 otherwise).
  };
  /// Layer `l` of `buffer`, a span with this network's parameter layout (parameters or gradients).
  [[nodiscard]] LayerView layer(int l, std::span<float> buffer) const;
  /// Layer `l` of this network's own parameters.
  [[nodiscard]] LayerView layer(int l) { return layer(l, params_); }

  /// Forward pass of `input` (input_size × batch); the result (output_size × batch) stays valid
  /// until the next forward() and is what backward() differentiates.
  ConstMatrixMap forward(const ConstMatrixMap& input);
  /// Forward pass of one sample; writes output_size values. Allocates nothing.
  void forward(std::span<const float> input, std::span<float> output);

  /// Backprop through the last forward(): given dL/dy (output_size × batch), writes dL/dθ into
  /// `grads` (parameter_count values, overwritten; empty to skip) and, if `grad_input` is not
  /// null, dL/dx (input_size × batch) into it.
  void backward(const ConstMatrixMap& grad_output, std::span<float> grads,
                MatrixMap* grad_input = nullptr);

  /// Samples per chunk of a batch (see the class comment).
  static constexpr int kChunkColumns = 128;

  /// Floating-point operations of the matrix products of one forward pass (2·m·n·k each).
  [[nodiscard]] double forward_flops(int batch) const;
  /// Of one backward pass: weight gradients always, input gradients of layer 1 if asked.
  [[nodiscard]] double backward_flops(int batch, bool grad_input) const;

 private:
  struct Offsets {
    std::size_t weight, bias, gain, shift;
  };
  void reserve(int batch);
  static int chunk_count(int batch);
  // Whether a pass over `chunks` chunks runs them on threads: one chunk a thread at least, each
  // chunk worth one (kParallelWork).
  [[nodiscard]] bool parallel_chunks(int chunks) const;
  // forward() / backward() of the columns [c0, c0 + n) of the current batch; backward writes that
  // chunk's parameter gradient into `grads` (overwritten; empty to skip).
  void forward_columns(int c0, int n);
  void backward_columns(int c0, int n, std::span<float> grads, MatrixMap* grad_input);
  [[nodiscard]] bool normed(int l) const { return spec_.normed(l); }

  MlpSpec spec_;
  AlignedVector<float> params_;
  std::vector<Offsets> offsets_;
  // Workspace per layer, capacity `capacity_` columns: pre-activations and activations, layer
  // norm's normalised values and per-column inverse std, and the backward pass's deltas.
  int capacity_ = 0;
  int batch_ = 0;
  std::vector<AlignedVector<float>> act_, normalized_, inv_std_, delta_;
  AlignedVector<float>
      chunk_grads_;  // the parameter gradients of chunks 1, 2, … (chunk 0's go to the caller's)
};

/// target ← τ·source + (1 − τ)·target over the whole buffer (Polyak averaging).
void soft_update(Mlp& target, const Mlp& source, float tau);
/// target ← source; both must have the same spec (std::invalid_argument otherwise).
void hard_copy(Mlp& target, const Mlp& source);

}  // namespace aerl
