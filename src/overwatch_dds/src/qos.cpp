#include "overwatch/dds/qos.hpp"

#include <stdexcept>
#include <string>

namespace overwatch::dds {

std::string_view to_string(Reliability r) {
  switch (r) {
    case Reliability::kBestEffort: return "best_effort";
    case Reliability::kReliable: return "reliable";
  }
  return "unknown";
}

std::string_view to_string(Durability d) {
  switch (d) {
    case Durability::kVolatile: return "volatile";
    case Durability::kTransientLocal: return "transient_local";
  }
  return "unknown";
}

std::string_view to_string(History h) {
  switch (h) {
    case History::kKeepLast: return "keep_last";
    case History::kKeepAll: return "keep_all";
  }
  return "unknown";
}

std::string_view to_string(LivelinessKind l) {
  switch (l) {
    case LivelinessKind::kAutomatic: return "automatic";
    case LivelinessKind::kManualByParticipant: return "manual_by_participant";
    case LivelinessKind::kManualByTopic: return "manual_by_topic";
  }
  return "automatic";
}

std::string_view to_string(SampleSize s) {
  switch (s) {
    case SampleSize::kSmall: return "small";
    case SampleSize::kLarge: return "large";
  }
  return "unknown";
}

std::string_view to_string(QosPolicy p) {
  switch (p) {
    case QosPolicy::kReliability: return "reliability";
    case QosPolicy::kDurability: return "durability";
    case QosPolicy::kDeadline: return "deadline";
    case QosPolicy::kLiveliness: return "liveliness";
    case QosPolicy::kHistory: return "history";
    case QosPolicy::kResourceLimits: return "resource_limits";
    case QosPolicy::kOwnership: return "ownership";
    case QosPolicy::kDestinationOrder: return "destination_order";
    case QosPolicy::kPresentation: return "presentation";
    case QosPolicy::kLatencyBudget: return "latency_budget";
    case QosPolicy::kPartition: return "partition";
    case QosPolicy::kDataRepresentation: return "data_representation";
    case QosPolicy::kTypeConsistency: return "type_consistency";
    case QosPolicy::kOther: return "other";
  }
  return "unknown";
}

namespace {

void Require(bool ok, const std::string& profile, std::string_view field,
             std::string_view allowed) {
  if (ok) return;
  throw std::invalid_argument("QoS profile \"" + profile + "\": " + std::string(field) +
                              " must be " + std::string(allowed));
}

QosProfile Make(std::string name, Reliability r, Durability d, std::int32_t depth) {
  QosProfile q;
  q.name = std::move(name);
  q.reliability = r;
  q.durability = d;
  q.history = History::kKeepLast;
  q.depth = depth;
  return q;
}

}  // namespace

void QosProfile::Validate() const {
  Require(!name.empty(), name, "name", "non-empty");
  Require(history == History::kKeepAll || (depth >= 1 && depth <= 10000), name, "depth",
          "in [1, 10000] for keep_last");
  Require(!deadline || deadline->count() > 0, name, "deadline", "> 0 when set");
  Require(!lifespan || lifespan->count() > 0, name, "lifespan", "> 0 when set");
  Require(!liveliness_lease || liveliness_lease->count() > 0, name, "liveliness_lease",
          "> 0 when set");
}

QosProfile QosProfile::Messages() {
  return Make("messages", Reliability::kBestEffort, Durability::kVolatile, 10);
}

QosProfile QosProfile::Commands(Duration deadline) {
  QosProfile q = Make("commands", Reliability::kReliable, Durability::kVolatile, 1);
  q.deadline = deadline;
  q.liveliness_lease = kCommandLivelinessLease;
  return q;
}

QosProfile QosProfile::CommandReader() {
  return Make("command_reader", Reliability::kReliable, Durability::kVolatile, 1);
}

QosProfile QosProfile::Ros2Default() {
  return Make("ros2_default", Reliability::kReliable, Durability::kVolatile, 10);
}

QosProfile QosProfile::SensorData() {
  return Make("sensor_data", Reliability::kBestEffort, Durability::kVolatile, 5);
}

QosProfile QosProfile::Images() {
  QosProfile q = Make("images", Reliability::kBestEffort, Durability::kVolatile, 5);
  q.sample_size = SampleSize::kLarge;
  return q;
}

QosProfile QosProfile::Map() {
  QosProfile q = Make("map", Reliability::kReliable, Durability::kTransientLocal, 1);
  q.sample_size = SampleSize::kLarge;
  return q;
}

QosProfile QosProfile::CoverSightings() {
  return Make("cover", Reliability::kBestEffort, Durability::kVolatile, 100);
}

QosProfile QosProfile::Clock() {
  return Make("clock", Reliability::kBestEffort, Durability::kVolatile, 1);
}

QosProfile QosProfile::WithReliability(Reliability r) const {
  QosProfile q = *this;
  q.reliability = r;
  return q;
}

QosProfile QosProfile::WithDurability(Durability d) const {
  QosProfile q = *this;
  q.durability = d;
  return q;
}

QosProfile QosProfile::WithHistory(History h, std::int32_t new_depth) const {
  QosProfile q = *this;
  q.history = h;
  q.depth = new_depth;
  return q;
}

QosProfile QosProfile::WithDeadline(std::optional<Duration> d) const {
  QosProfile q = *this;
  q.deadline = d;
  return q;
}

QosProfile QosProfile::WithLivelinessLease(std::optional<Duration> lease) const {
  QosProfile q = *this;
  q.liveliness_lease = lease;
  return q;
}

QosProfile QosProfile::WithLifespan(std::optional<Duration> new_lifespan) const {
  QosProfile q = *this;
  q.lifespan = new_lifespan;
  return q;
}

const std::vector<QosProfile>& NamedProfiles() {
  static const std::vector<QosProfile> kProfiles = {
      QosProfile::Messages(), QosProfile::Commands(), QosProfile::SensorData(),
      QosProfile::Images(),   QosProfile::Map(),      QosProfile::Clock(),
      QosProfile::CoverSightings()};
  return kProfiles;
}

bool operator==(const QosProfile& a, const QosProfile& b) {
  return a.name == b.name && a.reliability == b.reliability && a.durability == b.durability &&
         a.history == b.history && a.depth == b.depth && a.deadline == b.deadline &&
         a.lifespan == b.lifespan && a.liveliness == b.liveliness &&
         a.liveliness_lease == b.liveliness_lease && a.sample_size == b.sample_size;
}

}  // namespace overwatch::dds
