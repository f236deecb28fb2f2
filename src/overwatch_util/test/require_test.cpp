#include "overwatch/util/require.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "overwatch/util/option_error.hpp"

namespace overwatch::util {
namespace {

std::string MessageOf(double value, const Range& range) {
  try {
    RequireInRange("Foo.bar_m", value, range);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Range, ClosedKeepsBothEnds) {
  const Range r = Range::Closed(0.1, 2.6);
  EXPECT_TRUE(r.Contains(0.1));
  EXPECT_TRUE(r.Contains(2.6));
  EXPECT_FALSE(r.Contains(0.09));
  EXPECT_FALSE(r.Contains(2.61));
}

TEST(Range, OpenLowExcludesOnlyTheLowEnd) {
  const Range r = Range::OpenLow(0.0, 1.0);
  EXPECT_FALSE(r.Contains(0.0));
  EXPECT_TRUE(r.Contains(1e-12));
  EXPECT_TRUE(r.Contains(1.0));
  EXPECT_FALSE(r.Contains(1.0 + 1e-12));
}

TEST(Range, RejectsNonFiniteValues) {
  const Range r = Range::Closed(-1e300, 1e300);
  EXPECT_FALSE(r.Contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(r.Contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(r.Contains(-std::numeric_limits<double>::infinity()));
}

TEST(Range, PrintsShortestNumbers) {
  EXPECT_EQ(to_string(Range::Closed(1, 1 << 30)), "[1, 1073741824]");
  EXPECT_EQ(to_string(Range::OpenLow(0.1, 2.6)), "(0.1, 2.6]");
}

TEST(RequireInRange, AcceptsValuesInRange) {
  EXPECT_EQ(MessageOf(0.5, Range::Closed(0, 1)), "accepted");
}

TEST(RequireInRange, NamesFieldValueAndRange) {
  EXPECT_EQ(MessageOf(0, Range::Closed(1, 1000)), "Foo.bar_m = 0: must be in [1, 1000]");
  EXPECT_EQ(MessageOf(0, Range::OpenLow(0, 20)), "Foo.bar_m = 0: must be in (0, 20]");
  EXPECT_EQ(MessageOf(3, Range::OpenLow(0.1, 2.6)), "Foo.bar_m = 3: must be in (0.1, 2.6]");
  EXPECT_EQ(MessageOf(std::numeric_limits<double>::quiet_NaN(), Range::Closed(0, 1)),
            "Foo.bar_m = nan: must be in [0, 1]");
}

TEST(RequireInRange, ThrowsTheTypedErrorWithFieldValueAndProblem) {
  try {
    RequireInRange("camera.hfov_rad", 3, Range::OpenLow(0.1, 2.6));
    ADD_FAILURE() << "accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "camera.hfov_rad");
    EXPECT_EQ(e.value(), "3");
    EXPECT_EQ(e.problem(), "must be in (0.1, 2.6]");
    EXPECT_EQ(e.Detail(), "must be in (0.1, 2.6], got 3");
  }
}

TEST(OptionError, WithoutAValueNamesFieldAndProblem) {
  const OptionError e("ladar.range_min_m", "must be < ladar.range_max_m");
  EXPECT_STREQ(e.what(), "ladar.range_min_m: must be < ladar.range_max_m");
  EXPECT_TRUE(e.value().empty());
  EXPECT_EQ(e.Detail(), "must be < ladar.range_max_m");
}

}  // namespace
}  // namespace overwatch::util
