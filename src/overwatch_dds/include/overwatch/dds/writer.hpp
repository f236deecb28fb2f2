#pragma once
// A typed DDS writer over a plain overwatch::msgs struct. RAII: the vendor writer exists from
// construction to destruction. Not copyable; movable.
#include <memory>
#include <string>
#include <utility>

#include "overwatch/dds/detail/backend.hpp"
#include "overwatch/dds/detail/topic_types.hpp"
#include "overwatch/dds/events.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

template <class T>
class Writer {
  static_assert(detail::IsTopicType<T>::value, "T is not a topic type (detail/topic_types.hpp)");

 public:
  // topic is the DDS topic name, e.g. "rt/r4/cmd_vel" (overwatch/dds/topics.hpp). Throws
  // EntityError, std::invalid_argument for an invalid qos. The
  // participant's QoS file (qos_file.hpp) applies to qos.
  Writer(const Participant& participant, std::string topic, const QosProfile& qos,
         EventCallbacks callbacks = {})
      : events_(std::make_unique<EntityEvents>(std::move(topic), EntityKind::kWriter,
                                               std::move(callbacks))) {
    const QosProfile effective = participant.ResolveQos(events_->topic(), EntityKind::kWriter, qos);
    effective.Validate();
    impl_ = detail::CreateWriter<T>(participant.impl(),
                                    detail::EndpointSpec{events_->topic(), effective, events_.get()});
  }

  // Throws InvalidSampleError (nothing sent) or IoError.
  void Write(const T& sample) { impl_->Write(sample); }

  const std::string& topic() const { return events_->topic(); }
  const EntityEvents& events() const { return *events_; }

  // True once at least `count` readers are matched; false when timeout passes first.
  bool WaitForReaders(int count, Duration timeout) const {
    return events_->WaitFor([count](const EventCounts& c) { return c.matched >= count; },
                            timeout);
  }

 private:
  // Declared first so it is destroyed last: impl_'s listeners write to it.
  std::unique_ptr<EntityEvents> events_;
  std::unique_ptr<detail::WriterImpl<T>> impl_;
};

}  // namespace overwatch::dds
