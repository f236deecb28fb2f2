#include "overwatch/util/require.hpp"

#include <cmath>
#include <cstdio>

#include "overwatch/util/option_error.hpp"

namespace overwatch::util {

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

bool Range::Contains(double value) const {
  return std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
}

std::string to_string(const Range& range) {
  return (range.lo_open ? "(" : "[") + FormatNumber(range.lo) + ", " + FormatNumber(range.hi) + "]";
}

void RequireInRange(std::string_view name, double value, const Range& range) {
  if (range.Contains(value)) return;
  throw OptionError(std::string(name), FormatNumber(value), "must be in " + to_string(range));
}

}  // namespace overwatch::util
