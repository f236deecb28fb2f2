#include "overwatch/core/protocol/robot_message.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

namespace overwatch::protocol {
namespace {

constexpr double kMaxBearingDeg = 360.0;
constexpr double kMaxTurn = 1000000.0;
// A range beyond any camera estimate, small enough that two decimals survive a double (the
// spacing of doubles near 1e6 is 1e-10), so READY round-trips to 0.01 as the header promises.
constexpr double kMaxRangeM = 1000000.0;

// An ENDPOINT coordinate: the same bound as a range, for the same reason, either sign.
constexpr double kMaxCoordinateM = 1000000.0;

// What the single optional word after the keyword must be (kPoint: two required words).
enum class Argument : std::uint8_t { kNone, kBearingDeg, kTurn, kRangeM, kPoint };

struct Keyword {
  std::string_view word;
  MessageType type;
  Argument argument;
  bool required;  // the argument must be present
  bool hand_off;  // also takes '<turn> <next>' (the team's hand-off naming the next mover)
};

constexpr std::array<Keyword, 7> kKeywords = {{
    {"BEARING", MessageType::kBearing, Argument::kBearingDeg, true, false},
    {"MOVING", MessageType::kMoving, Argument::kTurn, false, false},
    {"WATCHING", MessageType::kWatching, Argument::kTurn, false, true},
    {"READY", MessageType::kReady, Argument::kRangeM, false, false},
    {"STOPPED", MessageType::kStopped, Argument::kNone, false, true},
    {"DANGER", MessageType::kDanger, Argument::kBearingDeg, false, false},
    {"ENDPOINT", MessageType::kEndpoint, Argument::kPoint, true, false},
}};

const Keyword* FindKeyword(std::string_view word) {
  for (const Keyword& k : kKeywords) {
    if (k.word == word) return &k;
  }
  return nullptr;
}

const Keyword* FindKeyword(MessageType type) {
  for (const Keyword& k : kKeywords) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsPrintableAscii(char c) { return c >= 0x20 && c <= 0x7e; }

// Words separated by exactly one space; nullopt for an empty text, a leading, trailing or
// doubled space, or a byte that is not printable ASCII.
std::optional<std::vector<std::string_view>> SplitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && !IsPrintableAscii(text[i])) return std::nullopt;
    if (i < text.size() && text[i] != ' ') continue;
    if (i == start) return std::nullopt;  // empty word
    words.push_back(text.substr(start, i - start));
    start = i + 1;
  }
  return words;
}

// Counts the run of digits at the start of s.
std::size_t DigitRun(std::string_view s) {
  std::size_t n = 0;
  while (n < s.size() && IsDigit(s[n])) ++n;
  return n;
}

// Decimal syntax: -?[0-9]+(\.[0-9]+)? (no '+', exponent, hex, inf or nan).
std::optional<double> ParseDecimal(std::string_view word) {
  std::string_view rest = word;
  if (!rest.empty() && rest.front() == '-') rest.remove_prefix(1);
  const std::size_t integer_digits = DigitRun(rest);
  if (integer_digits == 0) return std::nullopt;
  rest.remove_prefix(integer_digits);
  if (!rest.empty()) {
    if (rest.front() != '.') return std::nullopt;
    rest.remove_prefix(1);
    const std::size_t fraction_digits = DigitRun(rest);
    if (fraction_digits == 0 || fraction_digits != rest.size()) return std::nullopt;
  }
  double value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// Integer syntax: [0-9]+, value in [0, kMaxTurn].
std::optional<double> ParseTurn(std::string_view word) {
  if (word.empty() || DigitRun(word) != word.size()) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || value > kMaxTurn) {
    return std::nullopt;
  }
  return static_cast<double>(value);
}

bool InRange(Argument kind, double value) {
  switch (kind) {
    case Argument::kBearingDeg: return std::abs(value) <= kMaxBearingDeg;
    case Argument::kTurn: return value >= 0 && value <= kMaxTurn && std::floor(value) == value;
    case Argument::kRangeM: return value >= 0 && value <= kMaxRangeM;
    case Argument::kPoint: return std::abs(value) <= kMaxCoordinateM;
    case Argument::kNone: return false;
  }
  return false;
}

std::optional<double> ParseArgument(Argument kind, std::string_view word) {
  std::optional<double> value;
  switch (kind) {
    case Argument::kTurn: value = ParseTurn(word); break;
    case Argument::kBearingDeg:
    case Argument::kRangeM:
    case Argument::kPoint: value = ParseDecimal(word); break;
    case Argument::kNone: return std::nullopt;
  }
  if (!value || !InRange(kind, *value)) return std::nullopt;
  return *value + 0.0;  // -0 becomes +0
}

// Turns as integers, bearings and ranges with two decimals; nullopt when it cannot fit a text.
std::optional<std::string> FormatArgument(Argument kind, double value) {
  std::array<char, kMaxTextLength> buffer{};
  char* const first = buffer.data();
  char* const last = buffer.data() + buffer.size();
  std::to_chars_result result{};
  if (kind == Argument::kTurn) {
    result = std::to_chars(first, last, static_cast<std::uint64_t>(value));
  } else {
    const double hundredths = std::round(value * 100) / 100 + 0.0;  // never "-0.00"
    result = std::to_chars(first, last, hundredths, std::chars_format::fixed, 2);
  }
  if (result.ec != std::errc()) return std::nullopt;
  return std::string(first, result.ptr);
}

}  // namespace

bool IsRobotName(std::string_view name) {
  if (name.empty() || name.size() > kMaxRobotNameLength) return false;
  if (name.front() < 'a' || name.front() > 'z') return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || IsDigit(c) || c == '_')) return false;
  }
  return true;
}

std::string_view to_string(MessageType t) {
  if (const Keyword* k = FindKeyword(t)) return k->word;
  return "UNKNOWN";
}

ParsedMessage ParseMessage(std::string_view text) {
  if (text.size() > kMaxTextLength) return {};
  const auto words = SplitWords(text);
  if (!words || words->size() > 3) return {};
  const Keyword* keyword = FindKeyword(words->front());
  if (keyword == nullptr) return {};
  if (keyword->argument == Argument::kPoint) {  // 'ENDPOINT <x_m> <y_m>', both required
    if (words->size() != 3) return {};
    const std::optional<double> x = ParseArgument(Argument::kPoint, (*words)[1]);
    const std::optional<double> y = ParseArgument(Argument::kPoint, (*words)[2]);
    if (!x || !y) return {};
    return {keyword->type, std::nullopt, std::nullopt, ParsedMessage::Point{*x, *y}};
  }
  if (words->size() == 3) {  // '<keyword> <turn> <next>': a team hand-off
    if (!keyword->hand_off) return {};
    const std::optional<double> turn = ParseArgument(Argument::kTurn, (*words)[1]);
    if (!turn || !IsRobotName((*words)[2])) return {};
    return {keyword->type, turn, std::string((*words)[2]), std::nullopt};
  }
  if (words->size() == 1) {
    if (keyword->required) return {};
    return {keyword->type, std::nullopt, std::nullopt, std::nullopt};
  }
  const std::optional<double> argument = ParseArgument(keyword->argument, (*words)[1]);
  if (!argument) return {};
  return {keyword->type, argument, std::nullopt, std::nullopt};
}

std::string FormatMessage(MessageType type, std::optional<double> argument) {
  const Keyword* keyword = FindKeyword(type);
  if (keyword == nullptr) throw std::invalid_argument("FormatMessage: UNKNOWN cannot be sent");
  const std::string name(keyword->word);
  if (keyword->argument == Argument::kPoint) {
    throw std::invalid_argument("FormatMessage: " + name + " takes a point: use FormatEndpoint");
  }
  if (!argument) {
    if (keyword->required) {
      throw std::invalid_argument("FormatMessage: " + name + " needs an argument");
    }
    return name;
  }
  if (keyword->argument == Argument::kNone) {
    throw std::invalid_argument("FormatMessage: " + name + " takes no argument");
  }

  if (!std::isfinite(*argument) || !InRange(keyword->argument, *argument)) {
    throw std::invalid_argument("FormatMessage: " + name + " argument " +
                                std::to_string(*argument) + " is out of range");
  }
  const std::optional<std::string> word = FormatArgument(keyword->argument, *argument);
  if (!word || name.size() + 1 + word->size() > kMaxTextLength) {
    throw std::invalid_argument("FormatMessage: " + name + " text would exceed " +
                                std::to_string(kMaxTextLength) + " characters");
  }
  return name + " " + *word;
}

std::string FormatEndpoint(double x_m, double y_m) {
  std::string text = "ENDPOINT";
  for (const double v : {x_m, y_m}) {
    const std::optional<std::string> word =
        std::isfinite(v) && InRange(Argument::kPoint, v) ? FormatArgument(Argument::kPoint, v)
                                                         : std::nullopt;
    if (!word) {
      throw std::invalid_argument("FormatEndpoint: coordinate " + std::to_string(v) +
                                  " is not finite or out of [-1000000, 1000000]");
    }
    text += " " + *word;
  }
  return text;
}

std::string FormatHandOff(MessageType type, int turn, std::string_view next) {
  const Keyword* keyword = FindKeyword(type);
  if (keyword == nullptr || !keyword->hand_off) {
    throw std::invalid_argument("FormatHandOff: " + std::string(to_string(type)) +
                                " carries no hand-off");
  }
  if (!IsRobotName(next)) {
    throw std::invalid_argument("FormatHandOff: '" + std::string(next) +
                                "' is not a robot name ([a-z][a-z0-9_]{0,15})");
  }
  const std::optional<std::string> turn_text =
      InRange(Argument::kTurn, turn) ? FormatArgument(Argument::kTurn, turn) : std::nullopt;
  if (!turn_text) {
    throw std::invalid_argument("FormatHandOff: turn " + std::to_string(turn) +
                                " is out of [0, 1000000]");
  }
  return std::string(keyword->word) + " " + *turn_text + " " + std::string(next);
}

RobotMessage MakeMessage(std::string sender, std::string text, std::int64_t stamp_ns,
                         std::uint32_t number) {
  if (text.size() > kMaxTextLength) {
    throw std::invalid_argument("MakeMessage: text of " + std::to_string(text.size()) +
                                " characters; at most " + std::to_string(kMaxTextLength) +
                                " may be sent");
  }
  return RobotMessage{std::move(sender), std::move(text), stamp_ns, number};
}

bool DuplicateFilter::Accept(const RobotMessage& message) {
  const auto [it, first_from_sender] = newest_.try_emplace(message.sender, message.number);
  if (first_from_sender) return true;
  std::uint32_t& newest = it->second;
  if (message.number > newest || newest - message.number > kRestartGap) {
    newest = message.number;
    return true;
  }
  return false;
}

}  // namespace overwatch::protocol
