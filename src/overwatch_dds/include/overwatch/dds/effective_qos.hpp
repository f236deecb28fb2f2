#pragma once
// What each typed entity of a participant was created with, after the QoS file: for reports
// ("which QoS did this run use?"). Thread-safe.
#include <mutex>
#include <string>
#include <vector>

#include "overwatch/dds/events.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

struct TopicQos {
  std::string topic;
  EntityKind kind = EntityKind::kWriter;
  QosProfile qos;
};

class EffectiveQosLog {
 public:
  // Adds the entry unless an equal (topic, kind, qos) is already there.
  void Record(const TopicQos& entry);
  // In first-recorded order.
  std::vector<TopicQos> Entries() const;

 private:
  mutable std::mutex mutex_;
  std::vector<TopicQos> entries_;
};

}  // namespace overwatch::dds
