#include "core/checkpoint.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerl {
namespace {

namespace fs = std::filesystem;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerl_ckpt_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    path_ = dir_ / "net.ckpt";
    Rng rng(5);
    net_.init(rng, 0.1f);
    save_checkpoint(path_, net_, kEnvId);
    bytes_ = read(path_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<char> read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const std::vector<char>& bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  void expect_error(const std::string& needle) {
    try {
      load_checkpoint(path_);
      FAIL() << "loaded a bad file; expected: " << needle;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path_.string()), std::string::npos) << e.what();
    }
  }

  static constexpr const char* kEnvId = "Pendulum-v1";
  fs::path dir_, path_;
  Mlp net_{MlpSpec{{4, 8, 8, 2}, Activation::elu, OutputActivation::tanh, {true, true}}};
  std::vector<char> bytes_;
};

// Header offsets: magic 0, version 8, env id length 12, env id 16.., n, sizes.., then 4 bytes of
// flags, count, checksum.
constexpr std::size_t kVersionAt = 8, kIdLengthAt = 12, kCountAt = 16 + 11,
                      kFirstWidthAt = kCountAt + 4, kFlagsAt = kFirstWidthAt + 4 * 4;

TEST_F(CheckpointTest, RoundTripKeepsShapeEnvIdAndEveryParameter) {
  const Checkpoint checkpoint = load_checkpoint(path_);
  const Mlp& loaded = checkpoint.net;
  EXPECT_EQ(checkpoint.env_id, kEnvId);
  EXPECT_EQ(loaded.spec(), net_.spec());
  EXPECT_TRUE(std::equal(loaded.parameters().begin(), loaded.parameters().end(),
                         net_.parameters().begin()));
  EXPECT_EQ(bytes_.size(), kFlagsAt + 4 + 8 + 8 + net_.parameter_count() * 4);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path(), path_) << "temporary file left behind";
  }
}

// ERL's critic norms its second hidden layer only: layer-norm byte 2 and a flag per hidden layer.
TEST_F(CheckpointTest, LayerNormOnSomeHiddenLayersRoundTrips) {
  Mlp net(MlpSpec{{4, 8, 8, 1}, Activation::elu, OutputActivation::linear, {false, true}});
  Rng rng(6);
  net.init(rng);
  save_checkpoint(path_, net, kEnvId);
  const std::vector<char> bytes = read(path_);
  EXPECT_EQ(bytes[kFlagsAt + 2], 2);
  EXPECT_EQ(bytes.size(), kFlagsAt + 4 + 2 + 8 + 8 + net.parameter_count() * 4);
  const Checkpoint checkpoint = load_checkpoint(path_);
  EXPECT_EQ(checkpoint.net.spec(), net.spec());
  EXPECT_TRUE(std::equal(checkpoint.net.parameters().begin(), checkpoint.net.parameters().end(),
                         net.parameters().begin()));
  std::vector<char> bad = bytes;
  bad[kFlagsAt + 4] = 7;
  write(bad);
  expect_error("invalid layer-norm flag");
}

TEST_F(CheckpointTest, VersionThreeCarriesTheObservationNormalizer) {
  const ObservationNormalizer normalizer{.mean = Eigen::Vector4d(0.5, -1, 2, 0),
                                         .var = Eigen::Vector4d(1, 4, 0.25, 9),
                                         .clip = 5.0f,
                                         .epsilon = 1e-8};
  save_checkpoint(path_, net_, kEnvId, &normalizer);
  const std::vector<char> bytes = read(path_);
  EXPECT_EQ(bytes[kVersionAt], 4);
  EXPECT_EQ(bytes.size(), bytes_.size() + 4 + 8 + 2 * 4 * 8);
  const Checkpoint checkpoint = load_checkpoint(path_);
  ASSERT_TRUE(checkpoint.normalizer.has_value());
  EXPECT_EQ(*checkpoint.normalizer, normalizer);
  // Without one, the file is version 4 too, its flags byte 0.
  EXPECT_EQ(bytes_[kVersionAt], 4);
  EXPECT_EQ(bytes_[kFlagsAt + 3], 0);
  // A negative variance is refused, naming the normaliser.
  std::vector<char> bad = bytes;
  const std::size_t first_var = kFlagsAt + 4 + 8 + 4 + 8 + 4 * 8;
  for (int b = 0; b < 8; ++b) bad[first_var + b] = 0;
  bad[first_var + 6] = static_cast<char>(0xf0);
  bad[first_var + 7] = static_cast<char>(0xbf);  // sign and exponent bits of −1.0
  write(bad);
  expect_error("invalid observation normaliser");
  // The flag is refused in a version-2 file.
  bad = bytes_;
  bad[kVersionAt] = 2;
  bad[kFlagsAt + 3] = 1;
  write(bad);
  expect_error("invalid activation, layer-norm or flags byte");
}

TEST_F(CheckpointTest, MissingFile) {
  fs::remove(path_);
  expect_error("not found");
}

// Version 1 (no env id) still loads; the shipped policies are version 2 and record their env.
TEST_F(CheckpointTest, VersionOneFilesStillLoadAndShippedPoliciesRecordTheirEnv) {
  const fs::path v1 = fs::path(AERL_FUZZ_CORPUS_DIR) / "checkpoint" / "pendulum_v1.ckpt";
  ASSERT_EQ(read(v1)[kVersionAt], 1) << v1;
  EXPECT_EQ(load_checkpoint(v1).env_id, "");
  for (const char* env :
       {"BipedalWalker-v3", "HalfCheetahBulletEnv-v0", "LunarLanderContinuous-v3"}) {
    const fs::path shipped =
        fs::path(AERL_SOURCE_DATA_DIR) / "policies" / (std::string(env) + ".ckpt");
    ASSERT_EQ(read(shipped)[kVersionAt], 2) << shipped;
    const Checkpoint checkpoint = load_checkpoint(shipped);
    EXPECT_EQ(checkpoint.env_id, env);
    EXPECT_GT(checkpoint.net.parameter_count(), 0u);
  }
}

TEST_F(CheckpointTest, OverlongEnvId) {
  bytes_[kIdLengthAt + 1] = 1;  // 267 bytes
  write(bytes_);
  expect_error("env id of 267 bytes");
}

TEST_F(CheckpointTest, BadMagic) {
  bytes_[0] = 'X';
  write(bytes_);
  expect_error("not an AERL checkpoint");
}

TEST_F(CheckpointTest, UnsupportedVersion) {
  bytes_[kVersionAt] = 9;
  write(bytes_);
  expect_error("version 9");
}

TEST_F(CheckpointTest, ImpossibleWidth) {
  bytes_[kFirstWidthAt] = 0;
  write(bytes_);
  expect_error("layer width 0");
}

TEST_F(CheckpointTest, BadActivationByte) {
  bytes_[kFlagsAt] = 7;
  write(bytes_);
  expect_error("invalid activation");
}

TEST_F(CheckpointTest, ShapeMismatchingTheParameterCount) {
  bytes_[kFirstWidthAt] = 5;  // 5 inputs need 8 more weights than the file holds
  write(bytes_);
  expect_error("parameters, its layer shape has");
}

TEST_F(CheckpointTest, Truncated) {
  bytes_.resize(bytes_.size() - 3);
  write(bytes_);
  expect_error("truncated");
  bytes_.resize(10);
  write(bytes_);
  expect_error("truncated");
}

TEST_F(CheckpointTest, TrailingData) {
  bytes_.push_back(0);
  write(bytes_);
  expect_error("trailing data");
}

TEST_F(CheckpointTest, FlippedParameterBitIsCorruption) {
  bytes_[bytes_.size() - 5] ^= 0x10;
  write(bytes_);
  expect_error("corrupted");
}

// A checkpoint is refused, naming it, whichever bit of it changed: one bit of every byte tried.
TEST_F(CheckpointTest, EveryFlippedBitIsRefused) {
  for (std::size_t i = 0; i < bytes_.size(); ++i) {
    std::vector<char> bad = bytes_;
    bad[i] ^= static_cast<char>(1 << (i % 8));
    write(bad);
    try {
      load_checkpoint(path_);
      ADD_FAILURE() << "byte " << i << " flipped and loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path_.string()), std::string::npos) << e.what();
    }
  }
  std::printf("%zu positions of a %zu-byte checkpoint flipped, all refused\n", bytes_.size(),
              bytes_.size());
}

// Files before version 4 (FNV-1a checksums) still load, and their corruption is still found.
TEST_F(CheckpointTest, FnvChecksummedFilesStillLoad) {
  const fs::path v2 = fs::path(AERL_FUZZ_CORPUS_DIR) / "checkpoint" / "pendulum_v2.ckpt";
  ASSERT_EQ(read(v2)[kVersionAt], 2) << v2;
  EXPECT_GT(load_checkpoint(v2).net.parameter_count(), 0u);
  std::vector<char> bad = read(v2);
  bad[bad.size() - 3] ^= 0x04;
  write(bad);
  expect_error("corrupted");
}

TEST_F(CheckpointTest, UnwritableDirectory) {
  EXPECT_THROW(save_checkpoint(dir_ / "missing" / "net.ckpt", net_, kEnvId), std::runtime_error);
}

}  // namespace
}  // namespace aerl
