#pragma once
/// @file The facts a benchmark's figures depend on, added to Google Benchmark's context.

namespace aerl::bench {

/// Adds to the report's context: the kernels and threads of the products, the OPENBLAS_CORETYPE
/// and OPENBLAS_L2_SIZE settings in force, and the 1-minute load average at the start.
void add_machine_context();

}  // namespace aerl::bench
