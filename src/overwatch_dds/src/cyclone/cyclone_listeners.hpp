#pragma once
// Cyclone listeners that feed an EntityEvents (which outlives the listened entity).
#include <memory>

#include <dds/dds.h>

#include "overwatch/dds/events.hpp"

namespace overwatch::dds::cyclone {

struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

// Matched, incompatible QoS, deadline missed, liveliness lost.
ListenerPtr MakeWriterListener(EntityEvents& events);
// Data available, matched, incompatible QoS, deadline missed, liveliness changed.
ListenerPtr MakeReaderListener(EntityEvents& events);

}  // namespace overwatch::dds::cyclone
