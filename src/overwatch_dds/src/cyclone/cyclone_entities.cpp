// Cyclone DDS writers and readers for every topic type of idl/ (the templates are in
// cyclone_entities.hpp), and the participant factory.
#include "cyclone_binding.hpp"
#include "cyclone_entities.hpp"
#include "overwatch/dds/detail/topic_types.hpp"

namespace overwatch::dds::cyclone {

detail::ParticipantPtr CreateParticipant(const ParticipantOptions& options) {
  return std::make_shared<CycloneParticipant>(options);
}

OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_CYCLONE_INSTANTIATE)

}  // namespace overwatch::dds::cyclone
