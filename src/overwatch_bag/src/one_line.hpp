#pragma once
// Error messages of overwatch_bag quote strings from their input (a file, a YAML value); an
// error must stay one line whatever those hold (found by fuzzing: a compression name and a QoS
// value with newlines and carriage returns).
#include <string>
#include <string_view>

namespace overwatch::bag::detail {

// text with its control bytes (< 0x20, 0x7f) written as \xNN.
inline std::string OneLine(std::string_view text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace overwatch::bag::detail
