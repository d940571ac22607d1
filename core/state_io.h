#pragma once
/// @file The binary form of a run's full state, as snapshots hold it: what a resumed run reads
/// back to go on bit for bit where it was.
///
/// Values are written in the machine's byte order (a snapshot resumes on a machine like the one
/// that wrote it); every object's part starts with a named section, so that a reader that gets
/// out of step says where.

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace aerl {

/// Appends values to a byte string.
class StateWriter {
 public:
  /// Starts the part of the object `name`.
  void section(std::string_view name) { put(std::string(name)); }
  /// One arithmetic value (bool, integers, float, double) as its bytes.
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(T value) { bytes_.append(reinterpret_cast<const char*>(&value), sizeof value); }
  /// A run of values, preceded by its length.
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(std::span<const T> values) {
    put<std::uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  }
  /// A vector of values, preceded by its length.
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(const std::vector<T>& values) { put(std::span<const T>(values)); }
  /// A string, preceded by its length.
  void put(const std::string& text) {
    put<std::uint64_t>(text.size());
    bytes_ += text;
  }
  /// What was written.
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads back what a StateWriter wrote, in the same order. Every read past the end, section
/// name that differs or run whose length differs from the one expected throws
/// std::runtime_error naming the section.
class StateReader {
 public:
  /// Reads from `bytes` (which must outlive the reader).
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  /// Checks that the part of the object `name` starts here.
  void section(std::string_view name) {
    const std::string found = get_string();
    if (found != name) fail("expected section '" + std::string(name) + "', found '" + found + "'");
    section_ = name;
  }
  /// One arithmetic value.
  template <class T>
  requires std::is_arithmetic_v<T> T get() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  /// Reads into `value`.
  template <class T>
  requires std::is_arithmetic_v<T>
  void get(T& value) { value = get<T>(); }
  /// A run of values into `values`, whose length must be the run's.
  template <class T>
  requires std::is_arithmetic_v<T>
  void get(std::span<T> values) {
    const auto n = get<std::uint64_t>();
    if (n != values.size()) {
      fail("holds " + std::to_string(n) + " values where " + std::to_string(values.size()) +
           " are expected");
    }
    copy_into(values.data(), values.size_bytes());
  }
  /// A vector of values of any length.
  template <class T>
  requires std::is_arithmetic_v<T>
  void get(std::vector<T>& values) {
    const auto n = get<std::uint64_t>();
    if (n > remaining() / sizeof(T)) fail("is truncated");
    values.resize(n);
    copy_into(values.data(), n * sizeof(T));
  }
  /// A string.
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > remaining()) fail("is truncated");
    return std::string(take(n), n);
  }
  /// Bytes not read yet.
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - position_; }

 private:
  // The next `n` bytes into `to`; an empty run's `to` may be null, which memcpy may not be given.
  void copy_into(void* to, std::size_t n) {
    const char* from = take(n);
    if (n > 0) std::memcpy(to, from, n);
  }
  const char* take(std::size_t n) {
    if (n > remaining()) fail("is truncated");
    const char* at = bytes_.data() + position_;
    position_ += n;
    return at;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(
        "snapshot state" + (section_.empty() ? "" : " (section '" + section_ + "')") + " " + what);
  }

  std::string_view bytes_;
  std::size_t position_ = 0;
  std::string section_;
};

}  // namespace aerl
