// bench_nn: forward and backward passes of the shapes the algorithms use (one thread), whole TD3
// and DDPG updates and a bare sgemm as the peak to compare with (on 1 and 2 threads), and acting
// with one observation. `gflops` counts 2·m·n·k per matrix product.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "algos/ddpg.h"
#include "algos/sac.h"
#include "algos/td3.h"
#include "bench/context.h"
#include "bench/random_replay.h"
#include "bench/ratio_reporter.h"
#include "core/compute.h"
#include "core/mlp.h"
#include "core/replay_buffer.h"

namespace {

using aerl::Activation;
using aerl::Mlp;
using aerl::MlpSpec;
using aerl::OutputActivation;

/// A named network shape of the suite.
struct Shape {
  const char* name;
  MlpSpec spec;
};

const std::vector<Shape>& shapes() {
  static const std::vector<Shape> all{
      {"actor_17-256-256-6", {{17, 256, 256, 6}, Activation::relu, OutputActivation::tanh}},
      {"critic_23-256-256-1", {{23, 256, 256, 1}, Activation::relu, OutputActivation::linear}},
      {"critic_23-400-300-1",
       {{23, 400, 300, 1}, Activation::elu, OutputActivation::linear, {true, true}}},
      {"actor_17-128-128-6_ln",
       {{17, 128, 128, 6}, Activation::tanh, OutputActivation::tanh, {true, true}}},
      {"actor_17-64-64-6", {{17, 64, 64, 6}, Activation::relu, OutputActivation::tanh}},
  };
  return all;
}

aerl::Matrix random_matrix(int rows, int cols, aerl::Rng& rng) {
  aerl::Matrix m(rows, cols);
  for (float& v : m.reshaped()) v = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

void set_gflops(benchmark::State& state, double flops_per_iteration) {
  state.counters["gflops"] =
      benchmark::Counter(flops_per_iteration / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}

void forward(benchmark::State& state, const Shape* shape) {
  aerl::set_threads(1);
  const int batch = static_cast<int>(state.range(0));
  Mlp net(shape->spec);
  aerl::Rng rng(1);
  net.init(rng);
  const aerl::Matrix x = random_matrix(net.input_size(), batch, rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(net.forward(aerl::ConstMatrixMap(x.data(), x.rows(), batch)).data());
  }
  state.SetItemsProcessed(state.iterations() * batch);
  set_gflops(state, net.forward_flops(batch));
}

void backward(benchmark::State& state, const Shape* shape) {
  aerl::set_threads(1);
  const int batch = static_cast<int>(state.range(0));
  Mlp net(shape->spec);
  aerl::Rng rng(2);
  net.init(rng);
  const aerl::Matrix x = random_matrix(net.input_size(), batch, rng);
  const aerl::Matrix dy = random_matrix(net.output_size(), batch, rng);
  std::vector<float> grads(net.parameter_count());
  aerl::Matrix dx(net.input_size(), batch);
  aerl::MatrixMap dx_map(dx.data(), dx.rows(), batch);
  net.forward(aerl::ConstMatrixMap(x.data(), x.rows(), batch));
  for (auto _ : state) {
    net.backward(aerl::ConstMatrixMap(dy.data(), dy.rows(), batch), grads, &dx_map);
    benchmark::DoNotOptimize(grads.data());
  }
  state.SetItemsProcessed(state.iterations() * batch);
  set_gflops(state, net.backward_flops(batch, true));
}

// One observation through the TD3 actor shape: the acting cost inside an episode.
void BM_ActOne(benchmark::State& state) {
  aerl::set_threads(1);
  Mlp net(shapes()[0].spec);
  aerl::Rng rng(3);
  net.init(rng);
  std::vector<float> obs(17, 0.1f), action(6);
  for (auto _ : state) {
    net.forward(obs, action);
    benchmark::DoNotOptimize(action.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ActOne);

// FLOPs of the matrix products of one update of `learner` on a batch of `n`: the target actor,
// every target critic and every critic's regression step; and, once every `actor_period`
// updates, the actor step (actor and critic forward, critic backward to its inputs, actor
// backward).
double update_flops(const aerl::ActorCritic& learner, int n, int actor_period) {
  double critics = learner.target_actor().forward_flops(n);
  for (int i = 0; i < learner.critic_count(); ++i) {
    const aerl::Mlp& q = learner.critic(i);
    critics +=
        learner.target_critic(i).forward_flops(n) + q.forward_flops(n) + q.backward_flops(n, false);
  }
  const aerl::Mlp& pi = learner.actor();
  const aerl::Mlp& q = learner.critic(0);
  const double actor = pi.forward_flops(n) + q.forward_flops(n) + q.backward_flops(n, true) +
                       pi.backward_flops(n, false);
  return critics + actor / actor_period;
}

// A whole learner update on a buffer of 100k random transitions (observation 17, action 6),
// with the FLOPs of the products it makes, on range(0) threads.
template <class Learner, class Config>
void learner_update(benchmark::State& state, int actor_period) {
  aerl::set_threads(static_cast<int>(state.range(0)));
  const int obs = 17, act = 6;
  Config config;
  config.base.buffer_size = 100'000;
  Learner learner(obs, act, config, aerl::Rng(4));
  aerl::ReplayBuffer buffer = aerl::bench::random_replay(100'000, obs, act, 5);
  for (auto _ : state) learner.update(buffer);
  state.SetItemsProcessed(state.iterations());
  set_gflops(state, update_flops(learner, config.base.batch_size, actor_period));
}

// TD3 as its reference makes it: twin 256-256 critics and targets, the actor and targets every
// second update, batch 256.
void BM_Td3Update(benchmark::State& state) {
  learner_update<aerl::Td3, aerl::Td3Config>(state, aerl::Td3Config{}.policy_delay);
}
BENCHMARK(BM_Td3Update)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// DDPG as ERL runs it: 128-128 tanh actor with layer norm, 400-300 ELU critic with layer norm on
// its second layer, batch 128.
void BM_DdpgUpdate(benchmark::State& state) {
  learner_update<aerl::Ddpg, aerl::DdpgConfig>(state, 1);
}
BENCHMARK(BM_DdpgUpdate)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// FLOPs of one SAC update's products on a batch of `n`: the actor at s' and at s, both target
// critics at s', both critics' regression steps, both critics again at (s, ã) with their backward
// passes to their inputs, and the actor's backward pass.
double sac_update_flops(const aerl::Sac& learner, int n) {
  const aerl::Mlp& pi = learner.actor();
  double flops = 2 * pi.forward_flops(n) + pi.backward_flops(n, false);
  for (int i = 0; i < learner.critic_count(); ++i) {
    const aerl::Mlp& q = learner.critic(i);
    flops += learner.target_critic(i).forward_flops(n) + 2 * q.forward_flops(n) +
             q.backward_flops(n, false) + q.backward_flops(n, true);
  }
  return flops;
}

// SAC with the paper's settings: 256-256 actor [μ; log σ] and twin critics with targets, α
// learned, batch 256, on range(0) threads; the shapes of BM_Td3Update.
void BM_SacUpdate(benchmark::State& state) {
  aerl::set_threads(static_cast<int>(state.range(0)));
  const int obs = 17, act = 6;
  aerl::SacConfig config;
  config.base.buffer_size = 100'000;
  aerl::Sac learner(obs, act, config, aerl::Rng(4));
  aerl::ReplayBuffer buffer = aerl::bench::random_replay(100'000, obs, act, 5);
  for (auto _ : state) learner.update(buffer);
  state.SetItemsProcessed(state.iterations());
  set_gflops(state, sac_update_flops(learner, config.base.batch_size));
}
BENCHMARK(BM_SacUpdate)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The bare sgemm of the TD3 update's largest products, 256 × 256 by 256 × 256, through the same
// Eigen product as the networks' (so through OpenBLAS when the build routes it there), on
// range(1) threads.
void BM_SgemmPeak(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  aerl::set_threads(static_cast<int>(state.range(1)));
  aerl::Rng rng(6);
  const aerl::Matrix a = random_matrix(n, n, rng), b = random_matrix(n, n, rng);
  aerl::Matrix c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations());
  set_gflops(state, 2.0 * n * n * n);
}
BENCHMARK(BM_SgemmPeak)
    ->ArgNames({"n", "threads"})
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  aerl::bench::add_machine_context();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const Shape& shape : shapes()) {
    for (auto [kind, fn] :
         {std::pair{"BM_Forward/", &forward}, std::pair{"BM_Backward/", &backward}}) {
      auto* b = benchmark::RegisterBenchmark((kind + std::string(shape.name)).c_str(), fn, &shape);
      b->Arg(1)->Arg(100)->Arg(256);
    }
  }
  using Kind = aerl::bench::RatioReporter::Kind;
  aerl::bench::RatioReporter reporter;
  for (const std::string t : {"1", "2"}) {
    const std::string threads = "/threads:" + t + "/real_time";
    reporter.add_ratio("TD3 update gflops / sgemm 256 gflops, " + t + " thr",
                       "BM_Td3Update" + threads, "BM_SgemmPeak/n:256" + threads, Kind::fraction);
    reporter.add_ratio("DDPG update gflops / sgemm 256 gflops, " + t + " thr",
                       "BM_DdpgUpdate" + threads, "BM_SgemmPeak/n:256" + threads, Kind::fraction);
  }
  for (const std::string name : {"BM_Td3Update", "BM_DdpgUpdate", "BM_SgemmPeak/n:256"}) {
    reporter.add_ratio(name + ", 2 threads / 1", name + "/threads:2/real_time",
                       name + "/threads:1/real_time", Kind::speedup);
  }
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
