// FormatMessage on any (type, argument), and FormatEndpoint on any two doubles: each either
// throws std::invalid_argument with a one-line message, or returns a text of at most
// kMaxTextLength characters that ParseMessage reads back as the same type and argument (turns
// exactly, bearings, ranges and coordinates to 0.01).
// Input: 1 byte type (mod 8, kUnknown included), then optionally 8 bytes of an IEEE double, or
// for kEndpoint 16 bytes of two.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

using namespace overwatch::protocol;

namespace {

int CheckEndpoint(const std::uint8_t* data) {
  double x = 0, y = 0;
  std::memcpy(&x, data, sizeof x);
  std::memcpy(&y, data + sizeof x, sizeof y);
  const std::string what = "ENDPOINT " + std::to_string(x) + " " + std::to_string(y);
  std::string text;
  try {
    text = FormatEndpoint(x, y);
  } catch (const std::invalid_argument& e) {
    overwatch::fuzz::ExpectOneLine(e, "FormatEndpoint");
    OW_FUZZ_CHECK(!(std::abs(x) <= 1e6 && std::abs(y) <= 1e6), what + " refused");
    return 0;
  }
  OW_FUZZ_CHECK(text.size() <= kMaxTextLength, what + " -> " + text);
  const ParsedMessage back = ParseMessage(text);
  OW_FUZZ_CHECK(back.type == MessageType::kEndpoint && back.point, what + " -> " + text);
  OW_FUZZ_CHECK(std::abs(back.point->x_m - x) <= 0.005 + 1e-9, what + " -> " + text);
  OW_FUZZ_CHECK(std::abs(back.point->y_m - y) <= 0.005 + 1e-9, what + " -> " + text);
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto type = static_cast<MessageType>(size > 0 ? data[0] % 8 : 0);
  if (type == MessageType::kEndpoint && size == 17) return CheckEndpoint(data + 1);
  if (size != 1 && size != 9) return -1;  // not a (type, argument) pair: not kept
  std::optional<double> argument;
  if (size == 9) {
    double v = 0;
    std::memcpy(&v, data + 1, sizeof v);
    argument = v;
  }
  const std::string what = std::string(to_string(type)) + " " +
                           (argument ? std::to_string(*argument) : std::string("(none)"));
  std::string text;
  try {
    text = FormatMessage(type, argument);
  } catch (const std::invalid_argument& e) {
    overwatch::fuzz::ExpectOneLine(e, "FormatMessage");
    return 0;
  }
  OW_FUZZ_CHECK(type != MessageType::kUnknown, what);
  OW_FUZZ_CHECK(text.size() <= kMaxTextLength, what + " -> " + text);
  const ParsedMessage back = ParseMessage(text);
  OW_FUZZ_CHECK(back.type == type, what + " -> " + text);
  OW_FUZZ_CHECK(back.argument.has_value() == argument.has_value(), what + " -> " + text);
  if (argument) {
    const bool turn = type == MessageType::kMoving || type == MessageType::kWatching;
    const double error = std::abs(*back.argument - *argument);
    OW_FUZZ_CHECK(turn ? error == 0 : error <= 0.005 + 1e-9, what + " -> " + text);
  }
  return 0;
}
