#pragma once
// A behavior node's record of its run, for the deployment's report: JSON Lines, one object per
// line, times in sim seconds on the node's clock (rt/clock):
//   {"t":12.35,"state":"WATCH","v":0.0,"w":0.0}             every behavior tick (cmd_vel out)
//   {"t":12.35,"sent":{"n":7,"text":"WATCHING 3","stamp_ns":12350000000},"wall_ns":...}
//   {"t":12.40,"received":{"from":"r5","n":4,"text":"MOVING 3"},"wall_ns":...}
// wall_ns is the host's monotonic clock (CLOCK_MONOTONIC, shared by every process of the host,
// network namespaces included) when the record was written: the deployment's wall-time message
// latency. Logs without it (older ones) read back with no wall time.
//   {"t":31.20,"cover_choice":{...}}    each cover choice at the end of a bound's scan: the
//                                       walls weighed and why each was taken or not
//                                       (behavior::ToJson, core/behavior/cover_choice_trace.hpp)
//   {"t":80.00,"end":"MISSION_DONE"}                         last line, when the node ends
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::nodes::report {

// Why a behavior node ended.
enum class EndReason : std::uint8_t {
  kMissionDone,    // in END, and the companion finished (or has no companion)
  kCompanionLost,  // the companion's behavior lost liveliness mid-mission: stopped safely
  kTimedOut,       // max sim time reached
  kSensorsLost,    // no clock or no sensor data for too long: stopped
  kShutdown,       // SIGINT/SIGTERM
};
std::string_view to_string(EndReason reason);
std::optional<EndReason> ParseEndReason(std::string_view name);
std::optional<behavior::State> ParseState(std::string_view name);

struct TickRecord {
  double t_s = 0;
  behavior::State state = behavior::State::kStart;
  Twist2D cmd;
};

struct MessageRecord {
  double t_s = 0;
  protocol::RobotMessage message;
  std::optional<std::int64_t> wall_ns;  // host monotonic clock at the record
};

struct CoverChoiceRecord {
  double t_s = 0;
  std::string json;  // the trace's object, as written (one line)
};

struct BehaviorLog {
  std::vector<TickRecord> ticks;
  std::vector<CoverChoiceRecord> cover_choices;
  std::vector<MessageRecord> sent;
  std::vector<MessageRecord> received;
  std::optional<EndReason> end;
  double end_t_s = 0;
};

// Appends records as they happen (each line flushed, so a killed node leaves a usable log).
// Throws std::runtime_error when the file cannot be opened.
class BehaviorLogWriter {
 public:
  explicit BehaviorLogWriter(const std::string& path);
  void Tick(const TickRecord& tick);
  void Sent(double t_s, const protocol::RobotMessage& message);
  void Received(double t_s, const protocol::RobotMessage& message);
  // choice_json: one JSON object (behavior::ToJson of a CoverChoiceTrace).
  void CoverChoice(double t_s, const std::string& choice_json);
  void End(double t_s, EndReason reason);

 private:
  std::ofstream out_;
};

// Throws std::runtime_error naming the file and line of a malformed record. A truncated last
// line (a node killed mid-write) is ignored.
BehaviorLog ReadBehaviorLog(const std::string& path);

}  // namespace overwatch::nodes::report
