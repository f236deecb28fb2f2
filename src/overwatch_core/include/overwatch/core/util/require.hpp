#pragma once
// The range check every options struct's Validate() uses, so that "field out of range" reads
// the same in every package. Pure C++17.
#include <cstdint>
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

// How the message joins the value and the range.
enum class RangeMessage : std::uint8_t {
  kColon,  // "<name> = <value>: must be in <range>"
  kComma,  // "<name> = <value>, must be in <range>" (overwatch_sim's loader splits at ", ")
};

// Throws std::invalid_argument("<name> = <value>: must be in <range>") unless
// range.Contains(value). `name` is what the user can find: "<Struct>.<field>" or the YAML key.
void RequireInRange(std::string_view name, double value, const Range& range,
                    RangeMessage style = RangeMessage::kColon);

}  // namespace overwatch::util
