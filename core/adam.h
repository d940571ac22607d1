#pragma once
/// @file Adam over a flat parameter buffer, with optional gradient-norm clipping.

#include <cstddef>
#include <span>
#include <vector>

#include "core/aligned_vector.h"
#include "core/state_io.h"

namespace aerl {

/// Adam's hyperparameters (PyTorch's defaults).
struct AdamConfig {
  float learning_rate = 1e-3f;  ///< Step size.
  float beta1 = 0.9f;           ///< First-moment decay.
  float beta2 = 0.999f;         ///< Second-moment decay.
  float epsilon = 1e-8f;        ///< Added to √v̂.
  float max_grad_norm = 0.0f;   ///< Clip the gradient's global L2 norm to this; 0 = no clipping.
  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
};

/// Adam (Kingma & Ba) as PyTorch's torch.optim.Adam: bias-corrected moments, ε outside the root.
class Adam {
 public:
  /// An optimiser for `parameter_count` parameters.
  Adam(std::size_t parameter_count, AdamConfig config);

  /// One step: clips `grads` in place if configured, then updates `params`.
  void step(std::span<float> params, std::span<float> grads);

  /// The configuration.
  [[nodiscard]] const AdamConfig& config() const { return config_; }
  /// Steps taken.
  [[nodiscard]] long steps() const { return t_; }
  /// Writes the moments and the step count.
  void save(StateWriter& out) const;
  /// Reads what save() wrote for an optimiser of the same size.
  void load(StateReader& in);

 private:
  AdamConfig config_;
  AlignedVector<float> m_, v_;
  long t_ = 0;
};

/// The global L2 norm of `grads`; if it exceeds `max_norm`, scales them by max_norm/(norm + 1e-6)
/// as PyTorch's clip_grad_norm_ does. Returns the norm before clipping.
float clip_grad_norm(std::span<float> grads, float max_norm);

}  // namespace aerl
