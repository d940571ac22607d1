#pragma once
/// @file Checkpoint files of an Mlp: a small, validated, atomically written binary format.
///
/// Layout (little-endian):
///   magic    8 bytes  "AERLMLP\0"
///   version  u32      1
///   n        u32      number of layer widths (input, hidden..., output)
///   sizes    n × u32  the widths
///   hidden   u8       Activation (0 relu, 1 tanh, 2 elu, 3 leaky_relu)
///   output   u8       OutputActivation (0 linear, 1 tanh)
///   norm     u8       layer norm on hidden layers (0 or 1)
///   reserved u8       0
///   count    u64      number of parameters (must match the shape)
///   checksum u64      FNV-1a 64 of every byte before it and of the parameter bytes
///   params   count × float32, in Mlp::parameters() order
/// Nothing may follow the parameters.

#include <filesystem>

#include "core/mlp.h"

namespace aerl {

/// Writes `net` to `path` through a temporary file in the same directory renamed onto `path`, so
/// that `path` is never half-written. Throws std::runtime_error naming the file on failure.
void save_checkpoint(const std::filesystem::path& path, const Mlp& net);

/// Reads and validates a checkpoint. Throws std::runtime_error naming the file and the problem
/// (missing, not a checkpoint, unsupported version, bad shape, truncated, corrupted, trailing data).
Mlp load_checkpoint(const std::filesystem::path& path);

}  // namespace aerl
