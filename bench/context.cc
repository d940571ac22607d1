#include "bench/context.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/compute.h"

namespace aerl::bench {

void add_machine_context() {
  benchmark::AddCustomContext("aerl_kernels", describe(compute_backend()));
  benchmark::AddCustomContext("aerl_threads", std::to_string(threads()));
  for (const char* name : {"OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"}) {
    const char* value = std::getenv(name);
    benchmark::AddCustomContext(name, value != nullptr ? value : "(unset)");
  }
  double load[1] = {-1.0};
  ::getloadavg(load, 1);
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", load[0]);
  benchmark::AddCustomContext("load_average_1min", text);
}

}  // namespace aerl::bench
