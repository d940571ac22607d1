#include "report/number_text.h"

#include <cmath>
#include <cstdio>

namespace aerl {

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  std::string s = text;
  // "-0.0": the sign of a value that rounded to zero.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string mean_spread(double mean, double std, std::size_t samples, int digits) {
  if (samples < 2) return fixed(mean, digits);
  return fixed(mean, digits) + " ± " + fixed(std, digits);
}

std::string count_of(long n, std::string_view singular, std::string_view plural) {
  std::string noun(n == 1 || plural.empty() ? singular : plural);
  if (n != 1 && plural.empty()) noun += "s";
  return std::to_string(n) + " " + noun;
}

std::string right_aligned(std::string_view text, std::size_t width) {
  std::size_t shown = 0;
  for (char c : text) shown += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return std::string(width > shown ? width - shown : 0, ' ') + std::string(text);
}

}  // namespace aerl
