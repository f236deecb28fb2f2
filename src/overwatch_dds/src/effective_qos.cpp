#include "overwatch/dds/effective_qos.hpp"

namespace overwatch::dds {

void EffectiveQosLog::Record(const TopicQos& entry) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const TopicQos& e : entries_) {
    if (e.topic == entry.topic && e.kind == entry.kind && e.qos == entry.qos) return;
  }
  entries_.push_back(entry);
}

std::vector<TopicQos> EffectiveQosLog::Entries() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_;
}

}  // namespace overwatch::dds
