#pragma once
// The range check every options struct's Validate() uses, so that "field out of range" reads
// the same in every package and is always an OptionError. Pure C++17.
#include <string>
#include <string_view>

namespace overwatch::util {

// The values a field may take: [lo, hi], or (lo, hi] when lo_open. Both ends are finite.
struct Range {
  double lo = 0;
  double hi = 0;
  bool lo_open = false;

  static Range Closed(double lo, double hi) { return {lo, hi, false}; }   // [lo, hi]
  static Range OpenLow(double lo, double hi) { return {lo, hi, true}; }   // (lo, hi]

  // False for NaN and the infinities whatever the ends.
  bool Contains(double value) const;
};

// "[lo, hi]" or "(lo, hi]", each number as %.15g: "0.1", "3", "1073741824".
std::string to_string(const Range& range);
// A value as the messages quote it: %.15g ("0.1", "3", "nan").
std::string FormatNumber(double value);

// Throws OptionError(name, <value>, "must be in <range>") unless range.Contains(value), i.e.
// what() "<name> = <value>: must be in <range>". `name` is what the user can find: the YAML key
// ("camera.hfov_rad") or "<Struct>.<field>".
void RequireInRange(std::string_view name, double value, const Range& range);

}  // namespace overwatch::util
