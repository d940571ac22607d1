// Mlp: layout, initialisation, finite-difference gradient checks, updates, no allocation.

#include "core/mlp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "core/compute.h"

// Counts heap allocations, to check that acting with one observation allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}
// GCC cannot see that both replacements pair malloc with free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace aerl {
namespace {

Matrix random_matrix(int rows, int cols, Rng& rng, double scale = 1.0) {
  Matrix m(rows, cols);
  for (float& v : m.reshaped()) v = static_cast<float>(scale * rng.normal());
  return m;
}

// L = Σ c ⊙ net(x), evaluated in double from the float32 network output.
double loss(Mlp& net, const Matrix& x, const Matrix& c) {
  const ConstMatrixMap y = net.forward(ConstMatrixMap(x.data(), x.rows(), x.cols()));
  return (y.cast<double>().array() * c.cast<double>().array()).sum();
}

struct GradCase {
  Activation hidden;
  OutputActivation output;
  std::vector<bool> layer_norm;  ///< Per hidden layer of the 5-7-6-3 network.
};

class MlpGradientTest : public ::testing::TestWithParam<GradCase> {};

TEST_P(MlpGradientTest, MatchesCentralDifferences) {
  const GradCase p = GetParam();
  Mlp net(MlpSpec{{5, 7, 6, 3}, p.hidden, p.output, p.layer_norm});
  Rng rng(7);
  net.init(rng);
  // Non-trivial layer-norm gains and shifts, so that their gradients are exercised too.
  for (float& v : net.parameters()) v += static_cast<float>(0.05 * rng.normal());
  const int batch = 4;
  const Matrix x = random_matrix(5, batch, rng), c = random_matrix(3, batch, rng);

  loss(net, x, c);
  std::vector<float> grads(net.parameter_count());
  Matrix dx(5, batch);
  MatrixMap dx_map(dx.data(), 5, batch);
  net.backward(ConstMatrixMap(c.data(), 3, batch), grads, &dx_map);

  const float h = 1e-2f;
  auto check = [&](float& slot, double analytic, const char* what, std::size_t i) {
    const float saved = slot;
    slot = saved + h;
    const double up = loss(net, x, c);
    slot = saved - h;
    const double down = loss(net, x, c);
    slot = saved;
    const double numeric = (up - down) / (2.0 * h);
    EXPECT_NEAR(analytic, numeric, 2e-3 + 2e-2 * std::abs(numeric)) << what << " " << i;
  };
  auto params = net.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) check(params[i], grads[i], "parameter", i);
  Matrix xx = x;
  for (int i = 0; i < xx.size(); ++i) {
    const float saved = xx.data()[i];
    xx.data()[i] = saved + h;
    const double up = loss(net, xx, c);
    xx.data()[i] = saved - h;
    const double down = loss(net, xx, c);
    xx.data()[i] = saved;
    EXPECT_NEAR(dx.data()[i], (up - down) / (2.0 * h),
                2e-3 + 2e-2 * std::abs((up - down) / (2.0 * h)))
        << "input " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllActivations, MlpGradientTest,
    ::testing::Values(GradCase{Activation::relu, OutputActivation::linear, {}},
                      GradCase{Activation::tanh, OutputActivation::tanh, {}},
                      GradCase{Activation::elu, OutputActivation::linear, {}},
                      GradCase{Activation::leaky_relu, OutputActivation::tanh, {}},
                      GradCase{Activation::relu, OutputActivation::linear, {true, true}},
                      GradCase{Activation::tanh, OutputActivation::tanh, {true, true}},
                      GradCase{Activation::elu, OutputActivation::linear, {true, true}},
                      GradCase{Activation::elu, OutputActivation::linear, {false, true}},
                      GradCase{Activation::leaky_relu, OutputActivation::linear, {true, true}}));

// A batch of 280 is five chunks (4 × 64, 24), enough for two threads: its outputs are the chunks'
// own, its gradient the chunks' gradients summed, and neither depends on the thread count, to the
// last bit.
TEST(MlpTest, ABatchIsItsChunksWhateverTheThreads) {
  Mlp net(MlpSpec{{5, 70, 3}, Activation::elu, OutputActivation::tanh, {true}});
  Rng rng(9);
  net.init(rng);
  const int batch = 280;
  const Matrix x = random_matrix(5, batch, rng), dy = random_matrix(3, batch, rng);
  auto pass = [&](int c0, int n, std::vector<float>& grads, Matrix& dx) {
    const Matrix y = net.forward(ConstMatrixMap(x.data() + 5 * c0, 5, n));
    grads.assign(net.parameter_count(), 0.0f);
    dx.resize(5, n);
    MatrixMap dx_map(dx.data(), 5, n);
    net.backward(ConstMatrixMap(dy.data() + 3 * c0, 3, n), grads, &dx_map);
    return y;
  };
  std::vector<float> whole_grads, g;
  Matrix whole_dx, dx;
  set_threads(1);
  const Matrix whole = pass(0, batch, whole_grads, whole_dx);
  std::vector<float> sum(net.parameter_count(), 0.0f);
  for (int c0 = 0; c0 < batch; c0 += Mlp::kChunkColumns) {
    const int n = std::min(Mlp::kChunkColumns, batch - c0);
    const Matrix y = pass(c0, n, g, dx);
    EXPECT_TRUE(y.isApprox(whole.middleCols(c0, n), 1e-6f)) << c0;
    EXPECT_TRUE(dx.isApprox(whole_dx.middleCols(c0, n), 1e-6f)) << c0;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = c0 == 0 ? g[i] : sum[i] + g[i];
  }
  // Equal up to rounding: Eigen's vectorised reductions may group a chunk's sums differently
  // inside a larger buffer.
  for (std::size_t i = 0; i < sum.size(); ++i)
    EXPECT_NEAR(sum[i], whole_grads[i], 1e-5f * (1.0f + std::abs(sum[i]))) << i;
  set_threads(2);
  EXPECT_EQ(pass(0, batch, g, dx), whole);
  EXPECT_EQ(g, whole_grads);
  EXPECT_EQ(dx, whole_dx);
  set_threads(available_cores());
}

// One chunk of a wide network: its products run outside any parallel region, where a BLAS would
// split them by its own threads; they must not depend on the thread count either.
TEST(MlpTest, AWideOneChunkBatchIsTheSameWhateverTheThreads) {
  Mlp net(MlpSpec{{17, 256, 256, 6}, Activation::relu, OutputActivation::tanh});
  Rng rng(10);
  net.init(rng);
  const int batch = Mlp::kChunkColumns;
  const Matrix x = random_matrix(17, batch, rng), dy = random_matrix(6, batch, rng);
  auto pass = [&](std::vector<float>& grads) {
    const Matrix y = net.forward(ConstMatrixMap(x.data(), 17, batch));
    grads.assign(net.parameter_count(), 0.0f);
    net.backward(ConstMatrixMap(dy.data(), 6, batch), grads);
    return y;
  };
  std::vector<float> one, two;
  set_threads(1);
  const Matrix y1 = pass(one);
  set_threads(2);
  EXPECT_EQ(pass(two), y1);
  EXPECT_EQ(two, one);
  set_threads(available_cores());
}

TEST(MlpTest, ParameterLayoutAndCount) {
  Mlp plain(MlpSpec{{3, 4, 2}});
  EXPECT_EQ(plain.parameter_count(), 3u * 4 + 4 + 4 * 2 + 2);
  Mlp normed(MlpSpec{{3, 4, 2}, Activation::tanh, OutputActivation::tanh, {true}});
  EXPECT_EQ(normed.parameter_count(), 3u * 4 + 4 + 4 + 4 + 4 * 2 + 2);
  auto view = normed.layer(0);
  EXPECT_EQ(view.weight.data(), normed.parameters().data());
  EXPECT_EQ(view.bias.data(), normed.parameters().data() + 12);
  EXPECT_EQ(view.gain.size(), 4);
  EXPECT_EQ(normed.layer(1).gain.size(), 0) << "no layer norm on the output layer";
}

TEST(MlpTest, ParametersStartOnEigensPacketAlignment) {
  // Whatever the heap did before, so that vectorised sums run in the same order in every run.
  std::vector<std::vector<char>> clutter;
  for (std::size_t n = 1; n < 200; n += 7) {
    clutter.emplace_back(n);
    const Mlp mlp(MlpSpec{{3, 5, 2}});
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(mlp.parameters().data()) % EIGEN_MAX_ALIGN_BYTES, 0u)
        << n;
  }
}

TEST(MlpTest, ForwardComputesTheAffineMapsAndActivations) {
  Mlp net(MlpSpec{{2, 2, 1}, Activation::relu, OutputActivation::tanh});
  auto l0 = net.layer(0), l1 = net.layer(1);
  l0.weight << 1, -1, 2, 0.5;  // rows: [1, -1], [2, 0.5]
  l0.bias << 0.1f, -3;
  l1.weight << 0.5, 2;
  l1.bias << -0.2f;
  std::vector<float> y(1);
  net.forward(std::vector<float>{1.0f, 2.0f}, y);
  // hidden = relu([1 - 2 + 0.1, 2 + 1 - 3]) = [0, 0]; out = tanh(-0.2)
  EXPECT_FLOAT_EQ(y[0], std::tanh(-0.2f));
  net.forward(std::vector<float>{3.0f, 0.0f}, y);
  // hidden = relu([3.1, 3]) ; out = tanh(0.5·3.1 + 2·3 - 0.2)
  EXPECT_FLOAT_EQ(y[0], std::tanh(0.5f * 3.1f + 6.0f - 0.2f));
}

TEST(MlpTest, LayerNormNormalisesEachSample) {
  Mlp net(MlpSpec{{3, 4, 1}, Activation::relu, OutputActivation::linear, {true}});
  Rng rng(1);
  net.init(rng);
  // Gain 1, shift 0: before relu each column of the hidden layer has mean 0 and variance ~1.
  auto l1 = net.layer(1);
  l1.weight.setOnes();
  l1.bias.setZero();
  Matrix x = random_matrix(3, 5, rng, 3.0);
  const ConstMatrixMap y = net.forward(ConstMatrixMap(x.data(), 3, 5));
  for (int c = 0; c < 5; ++c) {
    // Σ relu(n) over a zero-mean, unit-variance column of 4 values lies in (0, 4].
    EXPECT_GT(y(0, c), 0.0f);
    EXPECT_LE(y(0, c), 4.0f);
  }
}

TEST(MlpTest, InitIsPyTorchDefaultAndDeterministicPerSeed) {
  MlpSpec spec{{16, 32, 4}, Activation::relu, OutputActivation::tanh, {true}};
  Mlp a(spec), b(spec), c(spec);
  Rng ra(3), rb(3), rc(4);
  a.init(ra, 0.1f);
  b.init(rb, 0.1f);
  c.init(rc, 0.1f);
  EXPECT_TRUE(std::equal(a.parameters().begin(), a.parameters().end(), b.parameters().begin()));
  EXPECT_FALSE(std::equal(a.parameters().begin(), a.parameters().end(), c.parameters().begin()));
  const auto l0 = a.layer(0), l1 = a.layer(1);
  EXPECT_LE(l0.weight.cwiseAbs().maxCoeff(), 0.25f);  // 1/√16
  EXPECT_GT(l0.weight.cwiseAbs().maxCoeff(), 0.24f);
  EXPECT_LE(l1.weight.cwiseAbs().maxCoeff(), 0.1f / std::sqrt(32.0f));
  EXPECT_GT(l1.weight.cwiseAbs().maxCoeff(), 0.09f / std::sqrt(32.0f));
  EXPECT_TRUE((l0.gain.array() == 1.0f).all());
  EXPECT_TRUE((l0.shift.array() == 0.0f).all());
}

TEST(MlpTest, SoftUpdateMovesByTauAndHardCopyCopies) {
  MlpSpec spec{{2, 3, 1}};
  Mlp target(spec), source(spec);
  std::fill(target.parameters().begin(), target.parameters().end(), 1.0f);
  std::fill(source.parameters().begin(), source.parameters().end(), 3.0f);
  soft_update(target, source, 0.25f);
  for (float v : target.parameters()) EXPECT_FLOAT_EQ(v, 1.5f);
  hard_copy(target, source);
  for (float v : target.parameters()) EXPECT_FLOAT_EQ(v, 3.0f);
  Mlp other(MlpSpec{{2, 4, 1}});
  EXPECT_THROW(hard_copy(other, source), std::invalid_argument);
  EXPECT_THROW(soft_update(other, source, 0.1f), std::invalid_argument);
}

TEST(MlpTest, ActingWithOneObservationDoesNotAllocate) {
  Mlp net(MlpSpec{{17, 256, 256, 6}, Activation::relu, OutputActivation::tanh, {true, true}});
  Rng rng(0);
  net.init(rng);
  std::vector<float> obs(17, 0.3f), action(6);
  net.forward(obs, action);
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) net.forward(obs, action);
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(MlpTest, RefusesBadShapesAndInputs) {
  EXPECT_THROW(Mlp(MlpSpec{{3}}), std::invalid_argument);
  EXPECT_THROW(Mlp(MlpSpec{{3, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(Mlp(MlpSpec{{3, 4, 1}, Activation::relu, OutputActivation::linear, {true, true}}),
               std::invalid_argument)
      << "two layer-norm flags for one hidden layer";
  EXPECT_THROW(Mlp(MlpSpec{{3, 4, 1}, Activation::relu, OutputActivation::linear, {false}}),
               std::invalid_argument)
      << "no layer normed is the empty list";
  EXPECT_EQ(MlpSpec::of(3, {4, 4}, 1, Activation::relu, OutputActivation::linear, {false, false}),
            MlpSpec::of(3, {4, 4}, 1, Activation::relu));
  Mlp net(MlpSpec{{3, 4, 2}});
  std::vector<float> y(2), wrong_y(3);
  EXPECT_THROW(net.forward(std::vector<float>{1, 2}, y), std::invalid_argument);
  EXPECT_THROW(net.forward(std::vector<float>{1, 2, 3}, wrong_y), std::invalid_argument);
  EXPECT_EQ(parse_activation("elu"), Activation::elu);
  EXPECT_THROW(parse_activation("gelu"), std::invalid_argument);
  EXPECT_THROW(parse_output_activation("relu"), std::invalid_argument);
}

}  // namespace
}  // namespace aerl
