#include "cli/number_checks.h"

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

namespace aerl::cli {
namespace {

// Whether `text` is all of one number of type T written in decimal digits, and that number.
template <class T>
bool parse_whole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

}  // namespace

CLI::Validator at_least_one() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long value = 0;
        if (parse_whole(text, value) && value >= 1) return "";
        return "must be an integer ≥ 1, got '" + text + "'";
      },
      // ASCII: CLI11 aligns the help's columns by bytes, and "≥" is three.
      ">= 1", "AT_LEAST_ONE");
}

CLI::Validator seed_range() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        if (!text.empty() && text[0] != '-' && text[0] != '+' && parse_whole(text, value))
          return "";
        return "expected an integer from 0 to " +
               std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
      },
      "0 to 2^64-1", "SEED");
}

}  // namespace aerl::cli
