#include "fuzz_check.hpp"

#include <cstdio>
#include <cstdlib>

namespace overwatch::fuzz {

void Fail(std::string_view property) {
  std::fprintf(stderr, "overwatch_fuzz: property broken: %.*s\n",
               static_cast<int>(property.size()), property.data());
  std::abort();
}

void ExpectOneLine(const std::exception& e, std::string_view where) {
  const std::string_view what = e.what();
  if (what.empty()) Fail(std::string(where) + ": an error with an empty message");
  if (what.find_first_of(std::string_view("\n\r\0", 3)) != std::string_view::npos) {
    Fail(std::string(where) + ": an error message of more than one line: " + Printable(what, 400));
  }
}

std::string Printable(std::string_view bytes, std::size_t max_len) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size() && i < max_len; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (bytes.size() > max_len) out += "...";
  return out;
}

}  // namespace overwatch::fuzz
