#pragma once
// What every target checks beyond the sanitizers. A broken property prints one line naming the
// target and the property, then aborts: libFuzzer saves the input as a crash-* file, and a
// corpus replay fails.
#include <exception>
#include <string>
#include <string_view>

namespace overwatch::fuzz {

[[noreturn]] void Fail(std::string_view property);

// A clean rejection: what() is not empty and is one line (no '\n', '\r' or NUL).
void ExpectOneLine(const std::exception& e, std::string_view where);

// A short printable rendering of bytes for messages ("READY 1\x00...").
std::string Printable(std::string_view bytes, std::size_t max_len = 80);

}  // namespace overwatch::fuzz

// Checks a property; `what` is evaluated only on failure.
#define OW_FUZZ_CHECK(cond, what)                                    \
  do {                                                               \
    if (!(cond)) ::overwatch::fuzz::Fail(std::string(#cond) + ": " + (what)); \
  } while (false)
