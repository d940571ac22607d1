#include "core/run_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/temp_dir_test.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;

using RunLogTest = testing::TempDirTest;

TEST_F(RunLogTest, ATableReadsBackAsWritten) {
  const RunLog log(dir_);
  RunLog::Table table = log.table("t.csv", {"steps", "score", "gap"});
  table.append({100, -1.25, std::nan("")});
  table.append({200, 3.0e-7, 1e300 * 1e300});
  const CsvTable t = read_csv_table(dir_ / "t.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"steps", "score", "gap"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], 100.0);
  EXPECT_EQ(t.rows[0][1], -1.25);
  EXPECT_TRUE(std::isnan(t.rows[0][2]));  // an empty cell: no value
  EXPECT_DOUBLE_EQ(t.rows[1][1], 3.0e-7);
  EXPECT_TRUE(std::isinf(t.rows[1][2]));
  EXPECT_EQ(t.column("score"), 1);
  EXPECT_EQ(t.column("nope"), -1);
}

TEST_F(RunLogTest, MalformedTablesAreRefusedNamingFileAndLine) {
  const RunLog log(dir_);
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    log.write("bad.csv", text);
    try {
      (void)read_csv_table(dir_ / "bad.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("", "no header");
  expect_error("a,b\n1,2\n3\n", "line 3 has 1 cells");
  expect_error("a,b\n1,2x\n", "line 2: '2x' is not a number");
  expect_error("a,b\n1,two\n", "'two' is not a number");
  EXPECT_THROW((void)read_csv_table(dir_ / "absent.csv"), std::runtime_error);
}

}  // namespace
}  // namespace aerl
