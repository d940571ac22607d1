#include "core/run_log.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"

namespace aerl {

RunLog::RunLog(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error || !std::filesystem::is_directory(dir_)) {
    throw std::runtime_error("cannot create run directory '" + dir_.string() + "'");
  }
}

RunLog::Table::Table(std::filesystem::path path, const std::vector<std::string>& columns)
    : path_(std::move(path)), columns_(columns.size()) {
  for (std::size_t i = 0; i < columns.size(); ++i) text_ += (i ? "," : "") + columns[i];
  text_ += '\n';
  write_file_atomically(path_, text_);
}

void RunLog::Table::append(const std::vector<double>& values) {
  assert(values.size() == columns_);
  char cell[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Integers print as integers, other values with full double precision.
    const double v = values[i];
    if (std::isnan(v)) {
      cell[0] = '\0';  // no value
    } else if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e15) {
      std::snprintf(cell, sizeof cell, "%.0f", v);
    } else {
      std::snprintf(cell, sizeof cell, "%.10g", v);
    }
    text_ += (i ? "," : "");
    text_ += cell;
  }
  text_ += '\n';
  ++rows_;
  write_file_atomically(path_, text_);
}

RunLog::Table RunLog::table(const std::string& name, const std::vector<std::string>& columns) const {
  return Table(dir_ / name, columns);
}

void RunLog::write(const std::string& name, const std::string& text) const {
  write_file_atomically(dir_ / name, text);
}

}  // namespace aerl
