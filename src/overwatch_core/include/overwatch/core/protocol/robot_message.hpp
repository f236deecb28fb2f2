#pragma once
// The inter-robot protocol (ARL-MR-589 2.1, 3.4): one line per robot carrying an 80-character
// text, a timestamp in nanoseconds and a message number.
//
// Text grammar (first word decides the type, words separated by single spaces, printable ASCII):
//   BEARING <deg>        absolute bearing to the endpoint, degrees, finite, in [-360, 360]
//   MOVING [<turn>]      the sender is bounding; turn = the pair's hand-off counter
//   WATCHING [<turn>]    the sender is in position and watching; turn as above
//   WATCHING <turn> <next>  as above, and turn <turn> is robot <next>'s (teams of 3 to 5)
//   READY [<range_m>]    ready for the mission; optional estimated range to the endpoint, metres,
//                        in [0, 1000000]
//   STOPPED              the sender has ended the mission
//   STOPPED <turn> <next>   as above, handing turn <turn> to robot <next> (teams of 3 to 5)
//   DANGER [<deg>]       movement seen; optional absolute bearing of the movement
//   ENDPOINT <x_m> <y_m>  the sender's estimate of the endpoint from its own sightings, in the
//                        arena frame every robot's odometry starts in (so up to both robots'
//                        drift); each coordinate in [-1000000, 1000000]. Not in the seed.
// turn is an integer in [0, 1000000]; next is a robot name, [a-z][a-z0-9_]{0,15}. Anything else (unknown first word, missing or malformed
// or out-of-range argument, extra words, over 80 characters, non-printable bytes) is kUnknown.
// Number syntax: <deg>, <range_m>, <x_m> and <y_m> are -?[0-9]+(.[0-9]+)? and <turn> is [0-9]+; so '+', an
// exponent, hex, "nan" and "inf" are malformed. Keywords are upper case only; an empty text, a
// leading, trailing or doubled space is malformed. Full table and hand-off: docs/protocol.md.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace overwatch::protocol {

inline constexpr std::size_t kMaxTextLength = 80;
inline constexpr std::size_t kMaxRobotNameLength = 16;

// True for a robot name of the grammar: [a-z][a-z0-9_]{0,15}.
bool IsRobotName(std::string_view name);

// Distinct values; the seed's Table A-1 gave WATCHING and DANGER both 1004 (a defect).
enum class MessageType : std::uint8_t {
  kBearing,
  kMoving,
  kWatching,
  kStopped,
  kDanger,
  kReady,
  kEndpoint,
  kUnknown,
};
std::string_view to_string(MessageType t);

// One sample on a robot's message line.
struct RobotMessage {
  std::string sender;        // robot name, e.g. "r4"
  std::string text;          // at most kMaxTextLength characters
  std::int64_t stamp_ns = 0; // sender's clock at generation
  std::uint32_t number = 0;  // per-sender sequence number, starting at 1
};

struct ParsedMessage {
  MessageType type = MessageType::kUnknown;
  // The single argument, by type: BEARING and DANGER a bearing in degrees, MOVING and WATCHING
  // the turn, READY the range in metres. Always set for BEARING; empty when not given.
  std::optional<double> argument;
  // The hand-off's next mover (WATCHING/STOPPED <turn> <next>); empty otherwise.
  std::optional<std::string> next;
  // ENDPOINT's point (always set for it; `argument` is then empty); empty for every other type.
  struct Point {
    double x_m = 0;
    double y_m = 0;
  };
  std::optional<Point> point;
};

// Parses text; never throws, any input is safe.
ParsedMessage ParseMessage(std::string_view text);

// Builds the text for a message; ParseMessage(FormatMessage(t, a)) gives back t and a (bearings
// and ranges to 0.01, turns exactly). Throws std::invalid_argument for kUnknown, an argument
// that the grammar does not allow for the type or that is out of range, a missing BEARING, or
// kEndpoint (FormatEndpoint).
std::string FormatMessage(MessageType type, std::optional<double> argument = std::nullopt);

// 'ENDPOINT <x_m> <y_m>' with two decimals each (parses back to 0.01). FormatMessage does not
// take kEndpoint (it has two arguments). Throws std::invalid_argument for a coordinate that is
// not finite or out of [-1000000, 1000000].
std::string FormatEndpoint(double x_m, double y_m);

// The team hand-off text '<WATCHING|STOPPED> <turn> <next>'. Throws std::invalid_argument for
// another type, a turn out of [0, 1000000] or a next that is not a robot name.
std::string FormatHandOff(MessageType type, int turn, std::string_view next);

// Throws std::invalid_argument when text is longer than kMaxTextLength (sending is an error).
RobotMessage MakeMessage(std::string sender, std::string text, std::int64_t stamp_ns,
                         std::uint32_t number);

// Per-sender de-duplication by message number: Accept returns false for a number already seen
// (or older than the newest seen) from that sender, true otherwise. A number far below the newest
// (more than kRestartGap) is taken as the sender having restarted and is accepted.
class DuplicateFilter {
 public:
  static constexpr std::uint32_t kRestartGap = 1000;
  bool Accept(const RobotMessage& message);

 private:
  std::map<std::string, std::uint32_t> newest_;
};

}  // namespace overwatch::protocol
