// ParseMessage on any bytes (the inter-robot message parser, robot_message.hpp), and the
// round trip: a text that parses to a message formats back to one that parses to the same
// type and argument (turns exactly, bearings and ranges to 0.01), and formatting is then a
// fixed point. Anything the parser accepts is checked against the grammar's outline.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace {

using namespace overwatch::protocol;
using overwatch::fuzz::Printable;

bool IsTurn(MessageType t) { return t == MessageType::kMoving || t == MessageType::kWatching; }

// What the header promises about every accepted text, checked without the parser's code.
void CheckOutline(std::string_view text, const ParsedMessage& m) {
  OW_FUZZ_CHECK(text.size() <= kMaxTextLength, Printable(text));
  for (const char c : text) OW_FUZZ_CHECK(c >= 0x20 && c <= 0x7e, Printable(text));
  const std::string_view keyword = to_string(m.type);
  OW_FUZZ_CHECK(text.substr(0, keyword.size()) == keyword, Printable(text));
  const bool has_words = m.argument.has_value() || m.point.has_value();
  OW_FUZZ_CHECK(has_words == (text.size() > keyword.size()), Printable(text));
  OW_FUZZ_CHECK(m.point.has_value() == (m.type == MessageType::kEndpoint), Printable(text));
  OW_FUZZ_CHECK(!(m.point && (m.argument || m.next)), Printable(text));
  if (m.point) {
    for (const double v : {m.point->x_m, m.point->y_m}) {
      OW_FUZZ_CHECK(std::isfinite(v) && std::abs(v) <= 1e6, Printable(text));
    }
  }
  OW_FUZZ_CHECK(m.type != MessageType::kBearing || m.argument, Printable(text));
  OW_FUZZ_CHECK(m.type != MessageType::kStopped || !m.argument, Printable(text));
  if (!m.argument) return;
  const double a = *m.argument;
  OW_FUZZ_CHECK(std::isfinite(a), Printable(text));
  if (IsTurn(m.type)) OW_FUZZ_CHECK(a >= 0 && a <= 1e6 && std::floor(a) == a, Printable(text));
  if (m.type == MessageType::kReady) OW_FUZZ_CHECK(a >= 0, Printable(text));
  if (m.type == MessageType::kBearing || m.type == MessageType::kDanger) {
    OW_FUZZ_CHECK(std::abs(a) <= 360, Printable(text));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ParsedMessage parsed = ParseMessage(text);
  if (parsed.type == MessageType::kUnknown) {
    OW_FUZZ_CHECK(!parsed.argument, Printable(text));
    return 0;
  }
  CheckOutline(text, parsed);

  if (parsed.point) {  // ENDPOINT: its own formatter, both coordinates to 0.01
    const std::string formatted = FormatEndpoint(parsed.point->x_m, parsed.point->y_m);
    const ParsedMessage again = ParseMessage(formatted);
    OW_FUZZ_CHECK(again.type == MessageType::kEndpoint && again.point, formatted);
    OW_FUZZ_CHECK(std::abs(again.point->x_m - parsed.point->x_m) <= 0.005 + 1e-9, formatted);
    OW_FUZZ_CHECK(std::abs(again.point->y_m - parsed.point->y_m) <= 0.005 + 1e-9, formatted);
    OW_FUZZ_CHECK(FormatEndpoint(again.point->x_m, again.point->y_m) == formatted, formatted);
    return 0;
  }
  std::string formatted;
  try {
    formatted = FormatMessage(parsed.type, parsed.argument);
  } catch (const std::invalid_argument& e) {
    overwatch::fuzz::Fail("'" + Printable(text) + "' parses but does not format back: " + e.what());
  }
  const ParsedMessage again = ParseMessage(formatted);
  OW_FUZZ_CHECK(again.type == parsed.type, Printable(text) + " -> " + formatted);
  OW_FUZZ_CHECK(again.argument.has_value() == parsed.argument.has_value(), formatted);
  if (parsed.argument) {
    const double error = std::abs(*again.argument - *parsed.argument);
    OW_FUZZ_CHECK(IsTurn(parsed.type) ? error == 0 : error <= 0.005 + 1e-9,
                  Printable(text) + " -> " + formatted);
  }
  OW_FUZZ_CHECK(FormatMessage(again.type, again.argument) == formatted, formatted);
  return 0;
}
