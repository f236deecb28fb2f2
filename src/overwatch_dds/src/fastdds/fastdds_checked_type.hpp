#pragma once
// The TopicDataType every Fast DDS reader and writer registers: fastddsgen's PubSubType with a
// deserialize that cannot throw. fastddsgen 2.3's deserialize catches only Fast CDR's
// NotEnoughMemoryException; its BadParamException (an encapsulation that is neither CDR_BE nor
// CDR_LE, a boolean that is neither 0 nor 1) escaped from DataReader::take into the node, so
// one malformed sample from any participant could end a process (found by the dds_wire fuzz
// target, docs/fuzzing.md). Here every Fast CDR exception is a refused sample (false), which
// Fast DDS drops, as it drops a truncated one.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace overwatch::dds::fastdds {

template <class Generated>
class CheckedPubSub : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace overwatch::dds::fastdds
