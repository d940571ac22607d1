#include "run/training.h"

#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>

#include "core/compute.h"
#include "run/build_info.h"
#include "run/run_dir.h"

namespace aerl {
namespace {

// What the matrix products ran on, with how many threads, and how loaded the machine was at the
// start: wall-clock figures depend on all three.
nlohmann::ordered_json compute_metadata() {
  const ComputeBackend backend = compute_backend();
  double load[1] = {-1.0};
  ::getloadavg(load, 1);
  return {{"blas", backend.blas},
          {"kernels", backend.kernels},
          {"simd", backend.simd},
          {"threads", threads()},
          {"cores", available_cores()},
          {"load_average_1min", load[0]}};
}

// config.json: what was run, on which host and build, then every resolved field.
nlohmann::ordered_json run_metadata(const ExperimentSpec& spec, const nlohmann::ordered_json& config) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"algo", spec.algo},
          {"env", spec.env},
          {"seed", spec.seed},
          {"overrides", spec.overrides},
          {"git_revision", build_info::kGitRevision},
          {"host", host},
          {"started_at", started},
          {"build", {{"type", build_info::kBuildType}, {"compiler", build_info::kCompiler}, {"native", build_info::kNative}}},
          {"compute", compute_metadata()},
          {"libraries",
           {{"eigen", build_info::kEigen},
            {"box2d", build_info::kBox2d},
            {"bullet", build_info::kBullet},
            {"yaml-cpp", build_info::kYamlCpp},
            {"nlohmann-json", build_info::kNlohmannJson},
            {"cli11", build_info::kCli11}}},
          {"config", config}};
}

}  // namespace

std::filesystem::path default_run_dir(const ExperimentSpec& spec) {
  return std::filesystem::path("runs") / (spec.algo + "-" + spec.env + "-s" + std::to_string(spec.seed));
}

TrainSummary train(const TrainRequest& request, const std::atomic<bool>& stop) {
  Experiment experiment = make_experiment(request.experiment);
  const bool population = has_population(request.experiment.algo);
  RunDir dir(request.out.empty() ? default_run_dir(request.experiment) : request.out, request.force);
  dir.write_config(run_metadata(request.experiment, experiment.config));
  Trainer trainer(experiment.trainer, *experiment.algorithm, *experiment.eval_env, dir, request.experiment.seed,
                  population);
  TrainSummary summary{.experiment = request.experiment, .dir = dir.path(), .population = population};
  summary.result = trainer.run(stop, request.progress);
  summary.steps = experiment.algorithm->step_account();
  return summary;
}

}  // namespace aerl
