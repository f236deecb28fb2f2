// Fast DDS writers and readers for the test IDL's topic types (test_types.hpp): the backend's
// templates with the test IDL's generated glue, exactly as fastdds_entities.cpp does for idl/.
#include "overwatch/test_msgs/fastdds_glue.hpp"
#include "fastdds_entities.hpp"
#include "test_types.hpp"

namespace overwatch::dds::fastdds {

OVERWATCH_TEST_MSGS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_FASTDDS_INSTANTIATE)

}  // namespace overwatch::dds::fastdds
