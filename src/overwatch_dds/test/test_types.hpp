#pragma once
// The test IDL's topic types (test/idl, overwatch::test_msgs) as topic types of Writer<T> and
// Reader<T>. Their entities are instantiated from the backends' templates in
// test_types_fastdds.cpp and test_types_cyclone.cpp, as the backends do for idl/.
#include "overwatch/dds/detail/topic_types.hpp"
#include "overwatch/test_msgs/topic_types.hpp"

OVERWATCH_TEST_MSGS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_DECLARE_TOPIC_TYPE)
