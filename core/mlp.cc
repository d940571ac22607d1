#include "core/mlp.h"

#include <Eigen/QR>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "core/compute.h"

namespace aerl {
namespace {

constexpr float kLayerNormEps = 1e-5f;  // PyTorch's LayerNorm default.
constexpr float kLeakySlope = 0.01f;    // PyTorch's LeakyReLU default.

// a = f(y) in place over n values. Every case is written without `select` (which Eigen 3.4
// evaluates one coefficient at a time, calling the scalar expf) so that it runs on SIMD packets:
// ELU = max(y, 0) + exp(min(y, 0)) − 1 (exp(y) − 1 is within 1e-7 of expm1 in float32) and
// leaky ReLU = max(y, slope·y) for a slope below 1.
void activate(Activation a, float* y, std::size_t n) {
  Eigen::Map<Eigen::ArrayXf> v(y, static_cast<Eigen::Index>(n));
  switch (a) {
    case Activation::relu:
      v = v.max(0.0f);
      break;
    case Activation::tanh:
      v = v.tanh();
      break;
    case Activation::elu:
      v = v.max(0.0f) + (v.min(0.0f).exp() - 1.0f);
      break;
    case Activation::leaky_relu:
      v = v.max(kLeakySlope * v);
      break;
  }
}

// d ← d ⊙ f'(y), with f' written in terms of the activation a = f(y); ELU's is min(a + 1, 1).
void multiply_derivative(Activation f, const float* a, float* d, std::size_t n) {
  const Eigen::Map<const Eigen::ArrayXf> act(a, static_cast<Eigen::Index>(n));
  Eigen::Map<Eigen::ArrayXf> delta(d, static_cast<Eigen::Index>(n));
  switch (f) {
    case Activation::relu:
      delta = (act > 0.0f).select(delta, 0.0f);
      break;
    case Activation::tanh:
      delta *= 1.0f - act.square();
      break;
    case Activation::elu:
      delta *= (act + 1.0f).min(1.0f);
      break;
    case Activation::leaky_relu:
      delta *= (act > 0.0f).select(1.0f, Eigen::ArrayXf::Constant(act.size(), kLeakySlope));
      break;
  }
}

}  // namespace

const char* to_string(Activation a) {
  switch (a) {
    case Activation::relu:
      return "relu";
    case Activation::tanh:
      return "tanh";
    case Activation::elu:
      return "elu";
    case Activation::leaky_relu:
      return "leaky_relu";
  }
  return "unknown";
}

const char* to_string(OutputActivation a) {
  switch (a) {
    case OutputActivation::tanh:
      return "tanh";
    case OutputActivation::clip:
      return "clip";
    case OutputActivation::linear:
      break;
  }
  return "linear";
}

Activation parse_activation(const std::string& name) {
  for (Activation a :
       {Activation::relu, Activation::tanh, Activation::elu, Activation::leaky_relu}) {
    if (name == to_string(a)) return a;
  }
  throw std::invalid_argument("unknown activation '" + name +
                              "'; expected relu, tanh, elu or leaky_relu");
}

OutputActivation parse_output_activation(const std::string& name) {
  if (name == "linear") return OutputActivation::linear;
  if (name == "tanh") return OutputActivation::tanh;
  if (name == "clip") return OutputActivation::clip;
  throw std::invalid_argument("unknown output activation '" + name +
                              "'; expected linear, tanh or clip");
}

MlpSpec MlpSpec::of(int in, const std::vector<int>& hidden, int out, Activation hidden_activation,
                    OutputActivation output_activation, const std::vector<bool>& layer_norm) {
  MlpSpec spec{{in}, hidden_activation, output_activation};
  spec.set_layer_norm(layer_norm);
  spec.sizes.insert(spec.sizes.end(), hidden.begin(), hidden.end());
  spec.sizes.push_back(out);
  return spec;
}

void MlpSpec::set_layer_norm(std::vector<bool> flags) {
  const bool any = std::find(flags.begin(), flags.end(), true) != flags.end();
  layer_norm = any ? std::move(flags) : std::vector<bool>{};
}

void MlpSpec::validate() const {
  if (sizes.size() < 2) {
    throw std::invalid_argument("MlpSpec.sizes needs an input and an output width, got " +
                                std::to_string(sizes.size()) + " sizes");
  }
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] < 1) {
      throw std::invalid_argument("MlpSpec.sizes[" + std::to_string(i) + "] is " +
                                  std::to_string(sizes[i]) + ", expected ≥ 1");
    }
  }
  if (!layer_norm.empty() && layer_norm.size() + 2 != sizes.size()) {
    throw std::invalid_argument("MlpSpec.layer_norm has " + std::to_string(layer_norm.size()) +
                                " flags, expected one per hidden layer (" +
                                std::to_string(sizes.size() - 2) + ") or none");
  }
  if (!layer_norm.empty() &&
      std::find(layer_norm.begin(), layer_norm.end(), true) == layer_norm.end())
    throw std::invalid_argument("MlpSpec.layer_norm has no true flag; none is the empty list");
}

std::size_t MlpSpec::parameter_count() const {
  std::size_t n = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const std::size_t in = sizes[l], out = sizes[l + 1];
    // Weights and biases, and a gain and a shift per unit of a normed hidden layer.
    n += in * out + out + (normed(static_cast<int>(l)) ? 2 * out : 0);
  }
  return n;
}

Mlp::Mlp(MlpSpec spec) : spec_(std::move(spec)) {
  spec_.validate();
  use_one_blas_thread();
  std::size_t n = 0;
  for (int l = 0; l < layer_count(); ++l) {
    const std::size_t in = spec_.sizes[l], out = spec_.sizes[l + 1];
    Offsets o{};
    o.weight = n;
    o.bias = n += in * out;
    o.gain = n += out;
    if (normed(l)) n += out;
    o.shift = n;
    if (normed(l)) n += out;
    offsets_.push_back(o);
  }
  params_.assign(n, 0.0f);
  act_.resize(layer_count() + 1);
  normalized_.resize(layer_count());
  inv_std_.resize(layer_count());
  delta_.resize(layer_count());
  reserve(1);
}

void Mlp::init(Rng& rng, float final_layer_scale) {
  for (int l = 0; l < layer_count(); ++l) {
    LayerView v = layer(l);
    const double bound = 1.0 / std::sqrt(static_cast<double>(spec_.sizes[l]));
    const float scale = l + 1 == layer_count() ? final_layer_scale : 1.0f;
    for (float& w : v.weight.reshaped()) w = scale * static_cast<float>(rng.uniform(-bound, bound));
    for (float& b : v.bias) b = scale * static_cast<float>(rng.uniform(-bound, bound));
    v.gain.setOnes();
    v.shift.setZero();
  }
}

void Mlp::init_orthogonal(Rng& rng, float hidden_gain, float output_gain) {
  for (int l = 0; l < layer_count(); ++l) {
    LayerView v = layer(l);
    const Eigen::Index rows = v.weight.rows(), cols = v.weight.cols();
    const bool wide = rows < cols;
    Eigen::MatrixXd normal(wide ? cols : rows, wide ? rows : cols);
    for (double& x : normal.reshaped()) x = rng.normal();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(normal);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(normal.rows(), normal.cols());
    const Eigen::VectorXd d = qr.matrixQR().diagonal();
    for (Eigen::Index c = 0; c < q.cols(); ++c) q.col(c) *= d[c] < 0 ? -1.0 : 1.0;
    const double gain = l + 1 == layer_count() ? output_gain : hidden_gain;
    v.weight = (gain * (wide ? Eigen::MatrixXd(q.transpose()) : q)).cast<float>();
    v.bias.setZero();
    v.gain.setOnes();
    v.shift.setZero();
  }
}

Mlp::LayerView Mlp::layer(int l, std::span<float> buffer) const {
  assert(buffer.size() == params_.size());
  const int in = spec_.sizes[l], out = spec_.sizes[l + 1];
  const Offsets& o = offsets_[l];
  const int norm = normed(l) ? out : 0;
  return LayerView{MatrixMap(buffer.data() + o.weight, out, in),
                   Eigen::Map<Eigen::VectorXf>(buffer.data() + o.bias, out),
                   Eigen::Map<Eigen::VectorXf>(buffer.data() + o.gain, norm),
                   Eigen::Map<Eigen::VectorXf>(buffer.data() + o.shift, norm)};
}

void Mlp::reserve(int batch) {
  if (batch <= capacity_) return;
  capacity_ = batch;
  act_[0].resize(static_cast<std::size_t>(spec_.sizes[0]) * batch);
  for (int l = 0; l < layer_count(); ++l) {
    const std::size_t out = static_cast<std::size_t>(spec_.sizes[l + 1]) * batch;
    act_[l + 1].resize(out);
    delta_[l].resize(out);
    if (normed(l)) {
      normalized_[l].resize(out);
      inv_std_[l].resize(batch);
    }
  }
}

int Mlp::chunk_count(int batch) { return (batch + kChunkColumns - 1) / kChunkColumns; }

bool Mlp::parallel_chunks(int chunks) const {
  return threads() > 1 && chunks >= threads() &&
         static_cast<long>(kChunkColumns) * static_cast<long>(parameter_count()) >= kParallelWork;
}

ConstMatrixMap Mlp::forward(const ConstMatrixMap& input) {
  if (input.rows() != input_size()) {
    throw std::invalid_argument("Mlp::forward: input has " + std::to_string(input.rows()) +
                                " rows, expected " + std::to_string(input_size()));
  }
  const int batch = static_cast<int>(input.cols());
  reserve(batch);
  batch_ = batch;
  MatrixMap(act_[0].data(), input_size(), batch) = input;
  const int chunks = chunk_count(batch);
  // Columns are independent: each chunk goes through every layer on its own.
#pragma omp parallel for schedule(static) \
    num_threads(std::min(threads(), chunks)) if (parallel_chunks(chunks))
  for (int c = 0; c < chunks; ++c) {
    const int c0 = c * kChunkColumns;
    forward_columns(c0, std::min(kChunkColumns, batch - c0));
  }
  return ConstMatrixMap(act_.back().data(), output_size(), batch);
}

void Mlp::forward_columns(int c0, int n) {
  for (int l = 0; l < layer_count(); ++l) {
    const int in = spec_.sizes[l], out = spec_.sizes[l + 1];
    auto v = layer(l, params_);
    const ConstMatrixMap x(act_[l].data() + static_cast<std::size_t>(c0) * in, in, n);
    MatrixMap y(act_[l + 1].data() + static_cast<std::size_t>(c0) * out, out, n);
    // The bias first, then the product added to it: one pass over y instead of zeroing it for the
    // product and adding the bias after (the same sums: the product's are added to y at once).
    for (int c = 0; c < n; ++c) y.col(c) = v.bias;
    y.noalias() += v.weight * x;
    if (normed(l)) {
      // Layer norm per sample (column): n = (y − mean)/√(var + ε); y ← gain ⊙ n + shift.
      MatrixMap normal(normalized_[l].data() + static_cast<std::size_t>(c0) * out, out, n);
      for (int c = 0; c < n; ++c) {
        const float mean = y.col(c).mean();
        const float var = (y.col(c).array() - mean).square().mean();
        const float inv = 1.0f / std::sqrt(var + kLayerNormEps);
        inv_std_[l][c0 + c] = inv;
        normal.col(c) = (y.col(c).array() - mean) * inv;
        y.col(c) = normal.col(c).cwiseProduct(v.gain) + v.shift;
      }
    }
    const std::size_t count = static_cast<std::size_t>(out) * n;
    if (l + 1 < layer_count()) {
      activate(spec_.hidden, y.data(), count);
    } else if (spec_.output == OutputActivation::tanh) {
      activate(Activation::tanh, y.data(), count);
    } else if (spec_.output == OutputActivation::clip) {
      y = y.cwiseMax(-1.0f).cwiseMin(1.0f);
    }
  }
}

void Mlp::forward(std::span<const float> input, std::span<float> output) {
  if (output.size() != static_cast<std::size_t>(output_size())) {
    throw std::invalid_argument("Mlp::forward: output has " + std::to_string(output.size()) +
                                " elements, expected " + std::to_string(output_size()));
  }
  const ConstMatrixMap y =
      forward(ConstMatrixMap(input.data(), static_cast<Eigen::Index>(input.size()), 1));
  std::copy(y.data(), y.data() + output.size(), output.begin());
}

void Mlp::backward(const ConstMatrixMap& grad_output, std::span<float> grads,
                   MatrixMap* grad_input) {
  const int batch = batch_;
  assert(grad_output.rows() == output_size() && grad_output.cols() == batch);
  assert(grads.empty() || grads.size() == params_.size());
  assert(grad_input == nullptr ||
         (grad_input->rows() == input_size() && grad_input->cols() == batch));
  MatrixMap(delta_[layer_count() - 1].data(), output_size(), batch) = grad_output;
  const int chunks = chunk_count(batch);
  // Each chunk's columns go back on their own; the parameter gradient is the sum of the chunks'
  // gradients, taken in chunk order whatever the threads.
  if (!grads.empty() && chunks > 1) {
    chunk_grads_.resize(static_cast<std::size_t>(chunks - 1) * params_.size());
  }
#pragma omp parallel for schedule(static) \
    num_threads(std::min(threads(), chunks)) if (parallel_chunks(chunks))
  for (int c = 0; c < chunks; ++c) {
    const int c0 = c * kChunkColumns;
    std::span<float> g =
        grads.empty() || c == 0
            ? grads
            : std::span<float>(chunk_grads_.data() + (c - 1) * params_.size(), params_.size());
    backward_columns(c0, std::min(kChunkColumns, batch - c0), g, grad_input);
  }
  if (grads.empty()) return;
  Eigen::Map<Eigen::ArrayXf> total(grads.data(), static_cast<Eigen::Index>(grads.size()));
  for (int c = 1; c < chunks; ++c) {
    total += Eigen::Map<const Eigen::ArrayXf>(chunk_grads_.data() + (c - 1) * params_.size(),
                                              total.size());
  }
}

void Mlp::backward_columns(int c0, int n, std::span<float> grads, MatrixMap* grad_input) {
  const int last = layer_count() - 1;
  for (int l = last; l >= 0; --l) {
    const int in = spec_.sizes[l], out = spec_.sizes[l + 1];
    MatrixMap d(delta_[l].data() + static_cast<std::size_t>(c0) * out, out, n);
    const std::size_t count = static_cast<std::size_t>(out) * n;
    // Through the activation: dL/d(pre-activation).
    const float* a = act_[l + 1].data() + static_cast<std::size_t>(c0) * out;
    if (l < last) {
      multiply_derivative(spec_.hidden, a, d.data(), count);
    } else if (spec_.output == OutputActivation::tanh) {
      multiply_derivative(Activation::tanh, a, d.data(), count);
    } else if (spec_.output == OutputActivation::clip) {
      for (std::size_t i = 0; i < count; ++i) d.data()[i] *= std::abs(a[i]) < 1.0f ? 1.0f : 0.0f;
    }
    auto v = layer(l, params_);
    if (normed(l)) {
      // Through layer norm: gain and shift gradients, then dL/dy of the affine output.
      const ConstMatrixMap normal(normalized_[l].data() + static_cast<std::size_t>(c0) * out, out,
                                  n);
      if (!grads.empty()) {
        auto g = layer(l, grads);
        g.gain.noalias() = d.cwiseProduct(normal).rowwise().sum();
        g.shift.noalias() = d.rowwise().sum();
      }
      for (int c = 0; c < n; ++c) {
        d.col(c) = d.col(c).cwiseProduct(v.gain);
        const float mean_d = d.col(c).mean();
        const float mean_dn = d.col(c).dot(normal.col(c)) / static_cast<float>(out);
        d.col(c) = inv_std_[l][c0 + c] *
                   (d.col(c).array() - mean_d - normal.col(c).array() * mean_dn).matrix();
      }
    }
    const ConstMatrixMap x(act_[l].data() + static_cast<std::size_t>(c0) * in, in, n);
    if (!grads.empty()) {
      auto g = layer(l, grads);
      g.weight.noalias() = d * x.transpose();
      g.bias.noalias() = d.rowwise().sum();
    }
    if (l > 0) {
      MatrixMap(delta_[l - 1].data() + static_cast<std::size_t>(c0) * in, in, n).noalias() =
          v.weight.transpose() * d;
    } else if (grad_input != nullptr) {
      grad_input->middleCols(c0, n).noalias() = v.weight.transpose() * d;
    }
  }
}

double Mlp::forward_flops(int batch) const {
  double flops = 0.0;
  for (int l = 0; l < layer_count(); ++l)
    flops += 2.0 * batch * spec_.sizes[l] * spec_.sizes[l + 1];
  return flops;
}

double Mlp::backward_flops(int batch, bool grad_input) const {
  // Every layer's weight gradient, every layer's input gradient but the first unless asked.
  return 2.0 * forward_flops(batch) -
         (grad_input ? 0.0 : 2.0 * batch * spec_.sizes[0] * spec_.sizes[1]);
}

void soft_update(Mlp& target, const Mlp& source, float tau) {
  if (!(target.spec() == source.spec())) {
    throw std::invalid_argument("soft_update: networks have different shapes");
  }
  auto t = target.parameters();
  const auto s = source.parameters();
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = tau * s[i] + (1.0f - tau) * t[i];
}

void hard_copy(Mlp& target, const Mlp& source) {
  if (!(target.spec() == source.spec())) {
    throw std::invalid_argument("hard_copy: networks have different shapes");
  }
  std::copy(source.parameters().begin(), source.parameters().end(), target.parameters().begin());
}

}  // namespace aerl
