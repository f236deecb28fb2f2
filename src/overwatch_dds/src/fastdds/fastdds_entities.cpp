// Fast DDS writers and readers for every topic type of idl/ (the templates are in
// fastdds_entities.hpp), and the participant factory.
#include "fastdds_binding.hpp"
#include "fastdds_entities.hpp"
#include "overwatch/dds/detail/topic_types.hpp"

namespace overwatch::dds::fastdds {

detail::ParticipantPtr CreateParticipant(const ParticipantOptions& options) {
  return std::make_shared<FastDdsParticipant>(options);
}

OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_FASTDDS_INSTANTIATE)

}  // namespace overwatch::dds::fastdds
