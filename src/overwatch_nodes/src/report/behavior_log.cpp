#include "overwatch/nodes/report/behavior_log.hpp"

#include <array>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "overwatch/nodes/util/wall_clock.hpp"

namespace overwatch::nodes::report {
namespace {

using nlohmann::json;

constexpr std::array<EndReason, 5> kReasons{EndReason::kMissionDone, EndReason::kCompanionLost,
                                             EndReason::kTimedOut, EndReason::kSensorsLost,
                                             EndReason::kShutdown};
constexpr std::array<behavior::State, 4> kStates{behavior::State::kStart,
                                                 behavior::State::kBoundForward,
                                                 behavior::State::kWatch, behavior::State::kEnd};

protocol::RobotMessage MessageOf(const json& j, const std::string& sender) {
  protocol::RobotMessage m;
  m.sender = j.value("from", sender);
  m.number = j.at("n").get<std::uint32_t>();
  m.text = j.at("text").get<std::string>();
  m.stamp_ns = j.value("stamp_ns", std::int64_t{0});
  return m;
}

std::optional<std::int64_t> WallOf(const json& j) {
  if (!j.contains("wall_ns")) return std::nullopt;
  return j.at("wall_ns").get<std::int64_t>();
}

void AddRecord(const json& j, BehaviorLog& log) {
  const double t = j.at("t").get<double>();
  if (j.contains("state")) {
    const auto state = ParseState(j.at("state").get<std::string>());
    if (!state) throw std::invalid_argument("unknown state " + j.at("state").dump());
    log.ticks.push_back({t, *state, {j.at("v").get<double>(), j.at("w").get<double>()}});
  } else if (j.contains("sent")) {
    log.sent.push_back({t, MessageOf(j.at("sent"), ""), WallOf(j)});
  } else if (j.contains("received")) {
    log.received.push_back({t, MessageOf(j.at("received"), ""), WallOf(j)});
  } else if (j.contains("cover_choice")) {
    log.cover_choices.push_back({t, j.at("cover_choice").dump()});
  } else if (j.contains("end")) {
    log.end = ParseEndReason(j.at("end").get<std::string>());
    if (!log.end) throw std::invalid_argument("unknown end reason " + j.at("end").dump());
    log.end_t_s = t;
  } else {
    throw std::invalid_argument("unknown record");
  }
}

}  // namespace

std::string_view to_string(EndReason reason) {
  switch (reason) {
    case EndReason::kMissionDone: return "MISSION_DONE";
    case EndReason::kCompanionLost: return "COMPANION_LOST";
    case EndReason::kTimedOut: return "TIMED_OUT";
    case EndReason::kSensorsLost: return "SENSORS_LOST";
    case EndReason::kShutdown: return "SHUTDOWN";
  }
  return "UNKNOWN";
}

std::optional<EndReason> ParseEndReason(std::string_view name) {
  for (EndReason r : kReasons) {
    if (to_string(r) == name) return r;
  }
  return std::nullopt;
}

std::optional<behavior::State> ParseState(std::string_view name) {
  for (behavior::State s : kStates) {
    if (behavior::to_string(s) == name) return s;
  }
  return std::nullopt;
}

BehaviorLogWriter::BehaviorLogWriter(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot write behavior log '" + path + "'");
}

void BehaviorLogWriter::Tick(const TickRecord& tick) {
  out_ << json{{"t", tick.t_s},
               {"state", std::string(behavior::to_string(tick.state))},
               {"v", tick.cmd.linear_mps},
               {"w", tick.cmd.angular_radps}}.dump()
       << '\n' << std::flush;
}

void BehaviorLogWriter::Sent(double t_s, const protocol::RobotMessage& m) {
  out_ << json{{"t", t_s},
               {"sent", {{"n", m.number}, {"text", m.text}, {"stamp_ns", m.stamp_ns}}},
               {"wall_ns", WallNs()}}
              .dump()
       << '\n' << std::flush;
}

void BehaviorLogWriter::Received(double t_s, const protocol::RobotMessage& m) {
  // The text may be anything an outside participant sent: dump() escapes it.
  out_ << json{{"t", t_s},
               {"received", {{"from", m.sender}, {"n", m.number}, {"text", m.text}}},
               {"wall_ns", WallNs()}}
              .dump(-1, ' ', false, json::error_handler_t::replace)
       << '\n' << std::flush;
}

void BehaviorLogWriter::CoverChoice(double t_s, const std::string& choice_json) {
  out_ << json{{"t", t_s}, {"cover_choice", json::parse(choice_json)}}.dump() << '\n'
       << std::flush;
}

void BehaviorLogWriter::End(double t_s, EndReason reason) {
  out_ << json{{"t", t_s}, {"end", std::string(to_string(reason))}}.dump() << '\n' << std::flush;
}

BehaviorLog ReadBehaviorLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read behavior log '" + path + "'");
  BehaviorLog log;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const bool last = in.peek() == std::char_traits<char>::eof();
    try {
      AddRecord(json::parse(line), log);
    } catch (const json::parse_error&) {
      if (last) break;  // a node killed mid-write leaves half a line at the end
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not JSON");
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return log;
}

}  // namespace overwatch::nodes::report
