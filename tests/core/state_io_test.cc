// The state's binary form: values, runs and strings read back as written, empty runs into
// containers that hold no storage, and every read past the end or out of step refused.

#include "core/state_io.h"

#include <gtest/gtest.h>

namespace aerl {
namespace {

TEST(StateIoTest, ValuesRunsAndStringsReadBackAsWritten) {
  StateWriter out;
  out.section("part");
  out.put(3.5);
  out.put(std::vector<float>{1.0F, 2.0F});
  out.put(std::string("text"));
  StateReader in(out.bytes());
  in.section("part");
  EXPECT_EQ(in.get<double>(), 3.5);
  std::vector<float> run;
  in.get(run);
  EXPECT_EQ(run, (std::vector<float>{1.0F, 2.0F}));
  EXPECT_EQ(in.get_string(), "text");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_THROW(in.get<int>(), std::runtime_error) << "past the end";
}

// An empty vector's data() may be null: reading an empty run into it copies nothing (the
// sanitizer build refuses a null pointer given to memcpy, even for no bytes).
TEST(StateIoTest, EmptyRunsReadIntoContainersWithoutStorage) {
  StateWriter out;
  out.put(std::vector<double>{});
  out.put(std::vector<double>{});
  StateReader in(out.bytes());
  std::vector<double> grown{1.0};
  grown.clear();
  grown.shrink_to_fit();
  in.get(grown);
  EXPECT_TRUE(grown.empty());
  std::vector<double> none;
  in.get(std::span<double>(none));
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(StateIoTest, ASectionOrRunLengthOutOfStepIsNamed) {
  StateWriter out;
  out.section("first");
  out.put(std::vector<int>{1, 2, 3});
  StateReader wrong_section(out.bytes());
  try {
    wrong_section.section("second");
    FAIL() << "a wrong section was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expected section 'second', found 'first'"),
              std::string::npos)
        << e.what();
  }
  StateReader wrong_length(out.bytes());
  wrong_length.section("first");
  std::vector<int> two(2);
  try {
    wrong_length.get(std::span<int>(two));
    FAIL() << "a run of another length was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(section 'first') holds 3 values where 2 are expected"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aerl
