#include "overwatch/core/util/require.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace overwatch::util {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

}  // namespace

bool Range::Contains(double value) const {
  return std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
}

std::string to_string(const Range& range) {
  return (range.lo_open ? "(" : "[") + Number(range.lo) + ", " + Number(range.hi) + "]";
}

void RequireInRange(std::string_view name, double value, const Range& range, RangeMessage style) {
  if (range.Contains(value)) return;
  const char* join = style == RangeMessage::kComma ? ", " : ": ";
  throw std::invalid_argument(std::string(name) + " = " + Number(value) + join + "must be in " +
                              to_string(range));
}

}  // namespace overwatch::util
