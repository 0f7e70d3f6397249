// FG_ASSERT (engine/check.h): compiled in here whatever the build type, it passes a true
// condition and aborts with the condition, file and line on a false one.
#undef NDEBUG
#include "engine/check.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

int checked_index(int i, int size) {
  FG_ASSERT(i >= 0 && i < size);
  return i;
}

TEST(CheckDeathTest, AFalseInvariantAbortsNamingIt) {
  EXPECT_EQ(checked_index(2, 3), 2);
  EXPECT_DEATH(checked_index(3, 3), "check_test.cpp:[0-9]+: invariant failed: i >= 0 && i < size");
}

}  // namespace
}  // namespace fg
