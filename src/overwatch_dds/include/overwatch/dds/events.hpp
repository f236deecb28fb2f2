#pragma once
// Status events of one writer or reader: matched, incompatible QoS, deadline missed,
// liveliness, data available. The vendor backends feed them from their listeners (any thread);
// callers read snapshots, wait on a condition with a deadline, or register callbacks.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

enum class EntityKind : std::uint8_t { kWriter, kReader };
std::string_view to_string(EntityKind k);

// Running totals since the entity was created.
struct EventCounts {
  std::int32_t matched = 0;                  // remote endpoints matched now
  std::int32_t matched_total = 0;            // matches ever
  std::int32_t incompatible_qos_total = 0;   // endpoints rejected for incompatible QoS
  QosPolicy last_incompatible_policy = QosPolicy::kOther;
  std::int32_t deadline_missed_total = 0;
  std::int32_t liveliness_lost_total = 0;    // writers: own liveliness lost
  std::int32_t alive_writers = 0;            // readers: matched writers alive now
  std::int32_t not_alive_writers = 0;        // readers: matched writers not alive now
  std::int32_t liveliness_changes = 0;       // readers: liveliness-changed events
  std::uint64_t data_available = 0;          // readers: data-available notifications
};

struct IncompatibleQosEvent {
  std::string_view topic;
  EntityKind side;
  QosPolicy policy;
  std::int32_t total;
};

// Optional callbacks, invoked on a vendor thread, never under a lock of overwatch_dds, before
// the new counts become visible to counts() and WaitFor(): a WaitFor that sees an event
// returns after its callback ran (for events of one entity, which vendors deliver from one
// listener thread). They must not block or throw; they may call Take() or Write().
struct EventCallbacks {
  std::function<void()> on_data;
  std::function<void(const EventCounts&)> on_matched;
  std::function<void(const IncompatibleQosEvent&)> on_incompatible_qos;
  std::function<void(const EventCounts&)> on_deadline_missed;
  std::function<void(const EventCounts&)> on_liveliness;
};

class EntityEvents {
 public:
  EntityEvents(std::string topic, EntityKind kind, EventCallbacks callbacks);
  EntityEvents(const EntityEvents&) = delete;
  EntityEvents& operator=(const EntityEvents&) = delete;

  const std::string& topic() const { return topic_; }
  EntityKind kind() const { return kind_; }
  EventCounts counts() const;

  // Blocks until predicate(counts) is true or timeout passes; returns the last predicate value.
  bool WaitFor(const std::function<bool(const EventCounts&)>& predicate, Duration timeout) const;

  // Fed by the vendor backends. Totals are the vendor's cumulative counts.
  void OnMatched(std::int32_t current, std::int32_t total);
  // Also logs a warning naming the topic, the side and the policy: never a silent drop.
  void OnIncompatibleQos(QosPolicy policy, std::int32_t total);
  void OnDeadlineMissed(std::int32_t total);
  void OnLivelinessLost(std::int32_t total);
  void OnLivelinessChanged(std::int32_t alive, std::int32_t not_alive);
  void OnDataAvailable();

 private:
  template <class UpdateFn>
  EventCounts Update(UpdateFn update);  // applies update to counts_, returns them
  void Publish();

  const std::string topic_;
  const EntityKind kind_;
  const EventCallbacks callbacks_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  EventCounts counts_;   // updated first, under mutex_
  EventCounts visible_;  // what counts() and WaitFor() see: counts_ once callbacks ran
};

}  // namespace overwatch::dds
