#include "overwatch/nodes/behavior/companion_monitor.hpp"

namespace overwatch::nodes {

std::string_view to_string(CompanionStatus status) {
  switch (status) {
    case CompanionStatus::kNotSeen: return "NOT_SEEN";
    case CompanionStatus::kAlive: return "ALIVE";
    case CompanionStatus::kFinished: return "FINISHED";
    case CompanionStatus::kLost: return "LOST";
  }
  return "UNKNOWN";
}

void CompanionMonitor::OnLiveliness(int alive_writers) {
  if (status_ == CompanionStatus::kFinished) return;
  if (alive_writers > 0) {
    status_ = CompanionStatus::kAlive;
  } else if (status_ == CompanionStatus::kAlive) {
    status_ = CompanionStatus::kLost;
  }
}

void CompanionMonitor::OnMessage(const protocol::RobotMessage& message) {
  if (protocol::ParseMessage(message.text).type == protocol::MessageType::kStopped) {
    status_ = CompanionStatus::kFinished;
  } else if (status_ == CompanionStatus::kNotSeen) {
    status_ = CompanionStatus::kAlive;  // data implies a live writer, whatever events lag
  }
}

}  // namespace overwatch::nodes
