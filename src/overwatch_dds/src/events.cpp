#include "overwatch/dds/events.hpp"

#include <utility>

#include <spdlog/spdlog.h>

namespace overwatch::dds {

std::string_view to_string(EntityKind k) {
  switch (k) {
    case EntityKind::kWriter: return "writer";
    case EntityKind::kReader: return "reader";
  }
  return "unknown";
}

EntityEvents::EntityEvents(std::string topic, EntityKind kind, EventCallbacks callbacks)
    : topic_(std::move(topic)), kind_(kind), callbacks_(std::move(callbacks)) {}

EventCounts EntityEvents::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return visible_;
}

bool EntityEvents::WaitFor(const std::function<bool(const EventCounts&)>& predicate,
                           Duration timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return predicate(visible_); });
}

template <class UpdateFn>
EventCounts EntityEvents::Update(UpdateFn update) {
  std::lock_guard<std::mutex> lock(mutex_);
  update(counts_);
  return counts_;
}

void EntityEvents::Publish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    visible_ = counts_;
  }
  changed_.notify_all();
}

void EntityEvents::OnMatched(std::int32_t current, std::int32_t total) {
  const auto c = Update([&](EventCounts& n) {
    n.matched = current;
    n.matched_total = total;
  });
  if (callbacks_.on_matched) callbacks_.on_matched(c);
  Publish();
}

void EntityEvents::OnIncompatibleQos(QosPolicy policy, std::int32_t total) {
  Update([&](EventCounts& n) {
    n.incompatible_qos_total = total;
    n.last_incompatible_policy = policy;
  });
  spdlog::warn("overwatch_dds: incompatible QoS on topic {} ({} side): policy {}", topic_,
               to_string(kind_), to_string(policy));
  if (callbacks_.on_incompatible_qos) {
    callbacks_.on_incompatible_qos(IncompatibleQosEvent{topic_, kind_, policy, total});
  }
  Publish();
}

void EntityEvents::OnDeadlineMissed(std::int32_t total) {
  const auto c = Update([&](EventCounts& n) { n.deadline_missed_total = total; });
  if (callbacks_.on_deadline_missed) callbacks_.on_deadline_missed(c);
  Publish();
}

void EntityEvents::OnLivelinessLost(std::int32_t total) {
  const auto c = Update([&](EventCounts& n) { n.liveliness_lost_total = total; });
  if (callbacks_.on_liveliness) callbacks_.on_liveliness(c);
  Publish();
}

void EntityEvents::OnLivelinessChanged(std::int32_t alive, std::int32_t not_alive) {
  const auto c = Update([&](EventCounts& n) {
    n.alive_writers = alive;
    n.not_alive_writers = not_alive;
    ++n.liveliness_changes;
  });
  if (callbacks_.on_liveliness) callbacks_.on_liveliness(c);
  Publish();
}

void EntityEvents::OnDataAvailable() {
  Update([](EventCounts& n) { ++n.data_available; });
  if (callbacks_.on_data) callbacks_.on_data();
  Publish();
}

}  // namespace overwatch::dds
