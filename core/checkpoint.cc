#include "core/checkpoint.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/checksum.h"

namespace aerl {
namespace {

static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");

constexpr char kMagic[8] = {'A', 'E', 'R', 'L', 'M', 'L', 'P', '\0'};
// Version 2 records the env id, version 3 an observation normaliser too, version 4 (written now)
// has version 3's layout with an XXH3 checksum in place of the FNV-1a one; versions 1 to 3 still
// load, checked by their FNV-1a.
constexpr std::uint32_t kVersion = 4;
constexpr std::uint8_t kHasNormalizer = 1;
constexpr std::uint32_t kMaxEnvIdLength = 256;
// Larger widths or depths are taken as a corrupted header, not a network.
constexpr std::uint32_t kMaxSizes = 64;
constexpr std::uint32_t kMaxWidth = 1 << 20;
// A larger file is not read into memory: it is taken for another kind of file.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 31;

std::uint64_t fnv1a(const unsigned char* data, std::size_t n,
                    std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    hash ^= data[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

// Version 4's checksum: XXH3-64 of the header's bytes followed by the parameters'.
std::uint64_t header_and_parameters_checksum(std::span<const unsigned char> header,
                                             std::span<const unsigned char> parameters) {
  std::string both(reinterpret_cast<const char*>(header.data()), header.size());
  both.append(reinterpret_cast<const char*>(parameters.data()), parameters.size());
  return checksum(both);
}

template <class T>
void put(std::vector<unsigned char>& out, T value) {
  const auto* p = reinterpret_cast<const unsigned char*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

// Reads fixed-size fields from a byte buffer, failing with the file's name when it runs out.
class Reader {
 public:
  Reader(std::span<const unsigned char> bytes, const std::string& name)
      : bytes_(bytes), name_(name) {}
  template <class T>
  T get(const char* field) {
    if (pos_ + sizeof(T) > bytes_.size()) {
      throw std::runtime_error("checkpoint '" + name_ + "' is truncated: it ends inside the " +
                               field + " field (" + std::to_string(bytes_.size()) + " bytes)");
    }
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  [[nodiscard]] std::size_t position() const { return pos_; }

 private:
  std::span<const unsigned char> bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

std::vector<unsigned char> header_bytes(const Mlp& net, const std::string& env_id,
                                        const ObservationNormalizer* normalizer) {
  std::vector<unsigned char> out(kMagic, kMagic + sizeof kMagic);
  const MlpSpec& spec = net.spec();
  put<std::uint32_t>(out, kVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(env_id.size()));
  out.insert(out.end(), env_id.begin(), env_id.end());
  put<std::uint32_t>(out, static_cast<std::uint32_t>(spec.sizes.size()));
  for (int s : spec.sizes) put<std::uint32_t>(out, static_cast<std::uint32_t>(s));
  put<std::uint8_t>(out, static_cast<std::uint8_t>(spec.hidden));
  put<std::uint8_t>(out, static_cast<std::uint8_t>(spec.output));
  // Layer norm: 0 none, 1 every hidden layer, 2 one flag byte per hidden layer after the flags.
  const bool every = !spec.layer_norm.empty() &&
                     std::all_of(spec.layer_norm.begin(), spec.layer_norm.end(), std::identity());
  put<std::uint8_t>(out, spec.layer_norm.empty() ? 0 : every ? 1 : 2);
  put<std::uint8_t>(out, normalizer != nullptr ? kHasNormalizer : 0);
  if (!spec.layer_norm.empty() && !every) {
    for (const bool normed : spec.layer_norm) put<std::uint8_t>(out, normed ? 1 : 0);
  }
  put<std::uint64_t>(out, net.parameter_count());
  if (normalizer != nullptr) {
    put<float>(out, normalizer->clip);
    put<double>(out, normalizer->epsilon);
    for (const Eigen::VectorXd* v : {&normalizer->mean, &normalizer->var}) {
      for (double x : *v) put<double>(out, x);
    }
  }
  return out;
}

}  // namespace

void save_checkpoint(const std::filesystem::path& path, const Mlp& net, const std::string& env_id,
                     const ObservationNormalizer* normalizer) {
  if (env_id.size() > kMaxEnvIdLength)
    throw std::runtime_error("env id '" + env_id + "' is too long for a checkpoint");
  if (normalizer != nullptr &&
      (normalizer->mean.size() != net.input_size() || normalizer->var.size() != net.input_size())) {
    throw std::invalid_argument(
        "an observation normaliser of " + std::to_string(normalizer->mean.size()) +
        " components for a network of " + std::to_string(net.input_size()) + " inputs");
  }
  std::vector<unsigned char> bytes = header_bytes(net, env_id, normalizer);
  const auto params = net.parameters();
  const auto* p = reinterpret_cast<const unsigned char*>(params.data());
  const std::size_t param_bytes = params.size() * sizeof(float);
  put<std::uint64_t>(bytes, header_and_parameters_checksum(bytes, {p, param_bytes}));
  bytes.insert(bytes.end(), p, p + param_bytes);

  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Checkpoint load_checkpoint(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::exists(path))
    throw std::runtime_error("checkpoint file '" + name + "' not found");
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw std::runtime_error("cannot read checkpoint '" + name + "'");
  if (std::filesystem::file_size(path) > kMaxFileBytes) {
    throw std::runtime_error(
        "checkpoint '" + name + "' is " + std::to_string(std::filesystem::file_size(path)) +
        " bytes, more than the " + std::to_string(kMaxFileBytes) + " a checkpoint may have");
  }
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  return parse_checkpoint(bytes, name);
}

Checkpoint parse_checkpoint(std::span<const unsigned char> bytes, const std::string& name) {
  Reader r(bytes, name);
  char magic[8];
  for (char& c : magic) c = static_cast<char>(r.get<std::uint8_t>("magic"));
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error("'" + name + "' is not an AERL checkpoint (bad magic)");
  }
  const auto version = r.get<std::uint32_t>("version");
  if (version < 1 || version > kVersion) {
    throw std::runtime_error("checkpoint '" + name + "' has version " + std::to_string(version) +
                             ", this build reads versions 1 to " + std::to_string(kVersion));
  }
  std::string env_id;
  if (version >= 2) {
    const auto length = r.get<std::uint32_t>("env id length");
    if (length > kMaxEnvIdLength) {
      throw std::runtime_error("checkpoint '" + name + "' has an env id of " +
                               std::to_string(length) + " bytes, expected at most " +
                               std::to_string(kMaxEnvIdLength));
    }
    for (std::uint32_t i = 0; i < length; ++i)
      env_id += static_cast<char>(r.get<std::uint8_t>("env id"));
  }
  const auto n = r.get<std::uint32_t>("layer count");
  if (n < 2 || n > kMaxSizes) {
    throw std::runtime_error("checkpoint '" + name + "' has " + std::to_string(n) +
                             " layer widths, expected 2 to " + std::to_string(kMaxSizes));
  }
  MlpSpec spec;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto width = r.get<std::uint32_t>("layer width");
    if (width < 1 || width > kMaxWidth) {
      throw std::runtime_error("checkpoint '" + name + "' has layer width " +
                               std::to_string(width) + " at position " + std::to_string(i) +
                               ", expected 1 to " + std::to_string(kMaxWidth));
    }
    spec.sizes.push_back(static_cast<int>(width));
  }
  const auto hidden = r.get<std::uint8_t>("hidden activation");
  const auto output = r.get<std::uint8_t>("output activation");
  const auto norm = r.get<std::uint8_t>("layer norm");
  const auto flags = r.get<std::uint8_t>("flags");
  if (hidden > 3 || output > 2 || norm > 2 || flags > (version >= 3 ? kHasNormalizer : 0)) {
    throw std::runtime_error("checkpoint '" + name +
                             "' has an invalid activation, layer-norm or flags byte");
  }
  spec.hidden = static_cast<Activation>(hidden);
  spec.output = static_cast<OutputActivation>(output);
  std::vector<bool> normed_layers(spec.sizes.size() - 2, norm == 1);
  if (norm == 2) {
    for (std::size_t l = 0; l < normed_layers.size(); ++l) {
      const auto normed = r.get<std::uint8_t>("layer-norm flag");
      if (normed > 1) {
        throw std::runtime_error("checkpoint '" + name + "' has an invalid layer-norm flag");
      }
      normed_layers[l] = normed == 1;
    }
  }
  spec.set_layer_norm(std::move(normed_layers));

  const auto count = r.get<std::uint64_t>("parameter count");
  if (count != spec.parameter_count()) {
    throw std::runtime_error("checkpoint '" + name + "' declares " + std::to_string(count) +
                             " parameters, its layer shape has " +
                             std::to_string(spec.parameter_count()));
  }
  std::optional<ObservationNormalizer> normalizer;
  if (flags == kHasNormalizer) {
    ObservationNormalizer n;
    n.clip = r.get<float>("normaliser clip");
    n.epsilon = r.get<double>("normaliser epsilon");
    const int width = spec.sizes.front();
    n.mean.resize(width);
    n.var.resize(width);
    for (double& x : n.mean) x = r.get<double>("normaliser mean");
    for (double& x : n.var) x = r.get<double>("normaliser variance");
    const auto bad = [](double x) { return !std::isfinite(x); };
    if (!(n.clip > 0) || !std::isfinite(n.clip) || !(n.epsilon >= 0) || bad(n.epsilon) ||
        std::any_of(n.mean.begin(), n.mean.end(), bad) ||
        std::any_of(n.var.begin(), n.var.end(),
                    [](double v) { return !(v >= 0) || !std::isfinite(v); })) {
      throw std::runtime_error("checkpoint '" + name + "' has an invalid observation normaliser");
    }
    normalizer = std::move(n);
  }
  const std::size_t header_end = r.position();
  const auto stored = r.get<std::uint64_t>("checksum");
  const std::size_t param_bytes = count * sizeof(float);
  const std::size_t expected = r.position() + param_bytes;
  if (bytes.size() != expected) {
    throw std::runtime_error("checkpoint '" + name + "' is " + std::to_string(bytes.size()) +
                             " bytes, expected " + std::to_string(expected) +
                             (bytes.size() < expected ? " (truncated)" : " (trailing data)"));
  }
  const unsigned char* p = bytes.data() + r.position();
  const std::uint64_t computed =
      version >= 4 ? header_and_parameters_checksum(bytes.first(header_end), {p, param_bytes})
                   : fnv1a(p, param_bytes, fnv1a(bytes.data(), header_end));
  if (computed != stored) {
    throw std::runtime_error("checkpoint '" + name +
                             "' is corrupted: its checksum does not match its contents (a bit "
                             "changed on disk, or a damaged copy); use another checkpoint or a "
                             "good copy of this one");
  }
  Mlp net(spec);
  std::memcpy(net.parameters().data(), p, param_bytes);
  return {std::move(net), std::move(env_id), std::move(normalizer)};
}

}  // namespace aerl
