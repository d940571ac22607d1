// libFuzzer target: the CSV reader of progress.csv and sigma.csv. Any input must read or be
// refused with a std::runtime_error naming the line.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/run_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const aerl::CsvTable table =
        aerl::parse_csv_table(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    (void)table.column("steps");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
