#include "common/error.hpp"

#include <gtest/gtest.h>

using musco::InputError;

TEST(InputError, NamesFileAndLine) {
  InputError e("walk.mot", 12, "expected 11 values, found 10");
  EXPECT_STREQ(e.what(), "walk.mot:12: expected 11 values, found 10");
  EXPECT_EQ(e.file(), "walk.mot");
  EXPECT_EQ(e.line(), 12);
}

TEST(InputError, NamesElement) {
  InputError e("model.osim", "<Body name=\"femur_r\">", "missing <mass>");
  EXPECT_STREQ(e.what(), "model.osim: <Body name=\"femur_r\">: missing <mass>");
}

TEST(InputError, FileOnly) {
  InputError e("model.osim", 0, "no such file");
  EXPECT_STREQ(e.what(), "model.osim: no such file");
}

TEST(Assert, ThrowsWithExpression) {
  try {
    MUSCO_ASSERT(1 + 1 == 3);
    FAIL() << "MUSCO_ASSERT did not throw";
  } catch (const musco::Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 + 1 == 3"), std::string::npos);
  }
}
