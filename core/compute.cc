#include "core/compute.h"

#include <omp.h>

#include <Eigen/Core>
#include <mutex>
#include <stdexcept>

#ifdef AERL_OPENBLAS
#include <cblas.h>
#endif

namespace aerl {

void set_threads(int n) {
  if (n < 1) throw std::invalid_argument("threads is " + std::to_string(n) + ", expected ≥ 1");
#ifdef AERL_OPENBLAS
  // One BLAS thread per product, whatever `n`: OpenBLAS's result for an element depends on how a
  // product is split, by its threads or by the caller, so only whole products run in parallel.
  // (OpenBLAS's OpenMP build sets OpenMP's thread count too: it goes first.)
  openblas_set_num_threads(1);
#endif
  omp_set_num_threads(n);
}

int threads() { return omp_get_max_threads(); }

void use_one_blas_thread() {
#ifdef AERL_OPENBLAS
  static std::once_flag once;
  std::call_once(once, [] {
    const int n = omp_get_max_threads();  // which openblas_set_num_threads() resets
    openblas_set_num_threads(1);
    omp_set_num_threads(n);
  });
#endif
}

int available_cores() { return omp_get_num_procs(); }

ComputeBackend compute_backend() {
  ComputeBackend b;
#ifdef AERL_OPENBLAS
  // OPENBLAS_VERSION is " OpenBLAS 0.3.21 ": trim it.
  std::string version = OPENBLAS_VERSION;
  version.erase(0, version.find_first_not_of(' '));
  version.erase(version.find_last_not_of(' ') + 1);
  b.blas = version + (openblas_get_parallel() == 2 ? " (OpenMP)" : " (not the OpenMP build)");
  b.kernels = openblas_get_corename();
#else
  b.blas = "none";
#endif
  b.simd = Eigen::SimdInstructionSetsInUse();
  return b;
}

std::string describe(const ComputeBackend& backend) {
  std::string s = backend.blas == "none" ? "Eigen's own products" : backend.blas;
  if (!backend.kernels.empty()) s += ", " + backend.kernels + " kernels";
  return s + "; Eigen " + backend.simd;
}

}  // namespace aerl
