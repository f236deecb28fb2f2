#pragma once
// A typed DDS reader over a plain overwatch::msgs struct. RAII, not copyable, movable.
// Take() and WaitForData() are for one consumer thread; events and callbacks are thread-safe.
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "overwatch/dds/detail/backend.hpp"
#include "overwatch/dds/detail/topic_types.hpp"
#include "overwatch/dds/events.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

template <class T>
class Reader {
  static_assert(detail::IsTopicType<T>::value, "T is not a topic type (detail/topic_types.hpp)");

 public:
  static constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();

  // Throws EntityError, std::invalid_argument for an invalid qos. The
  // participant's QoS file (qos_file.hpp) applies to qos.
  Reader(const Participant& participant, std::string topic, const QosProfile& qos,
         EventCallbacks callbacks = {})
      : events_(std::make_unique<EntityEvents>(std::move(topic), EntityKind::kReader,
                                               std::move(callbacks))) {
    const QosProfile effective = participant.ResolveQos(events_->topic(), EntityKind::kReader, qos);
    effective.Validate();
    impl_ = detail::CreateReader<T>(participant.impl(),
                                    detail::EndpointSpec{events_->topic(), effective, events_.get()});
  }

  // Removes and returns up to max_samples received samples, oldest first; empty if none.
  // Throws IoError.
  std::vector<T> Take(std::size_t max_samples = kAll) {
    taken_notifications_ = events_->counts().data_available;
    std::vector<T> out;
    impl_->Take(out, max_samples);
    return out;
  }

  // True when data arrived since the last Take() (it may already have been taken by it);
  // false when timeout passes first.
  bool WaitForData(Duration timeout) const {
    const auto seen = taken_notifications_;
    return events_->WaitFor([seen](const EventCounts& c) { return c.data_available > seen; },
                            timeout);
  }

  // True once at least `count` writers are matched; false when timeout passes first.
  bool WaitForWriters(int count, Duration timeout) const {
    return events_->WaitFor([count](const EventCounts& c) { return c.matched >= count; },
                            timeout);
  }

  const std::string& topic() const { return events_->topic(); }
  const EntityEvents& events() const { return *events_; }

 private:
  std::unique_ptr<EntityEvents> events_;  // destroyed last: impl_'s listeners write to it
  std::unique_ptr<detail::ReaderImpl<T>> impl_;
  std::uint64_t taken_notifications_ = 0;
};

}  // namespace overwatch::dds
