// Cyclone DDS writers and readers for the test IDL's topic types (test_types.hpp): the backend's
// templates with the test IDL's generated glue, exactly as cyclone_entities.cpp does for idl/.
#include "overwatch/test_msgs/cyclone_glue.hpp"
#include "cyclone_entities.hpp"
#include "test_types.hpp"

namespace overwatch::dds::cyclone {

OVERWATCH_TEST_MSGS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_CYCLONE_INSTANTIATE)

}  // namespace overwatch::dds::cyclone
