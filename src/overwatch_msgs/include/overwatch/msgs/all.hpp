#pragma once
// Every vendor-neutral topic type, in one include.
#include "overwatch/msgs/builtin_interfaces.hpp"
#include "overwatch/msgs/geometry_msgs.hpp"
#include "overwatch/msgs/nav_msgs.hpp"
#include "overwatch/msgs/overwatch_msgs.hpp"
#include "overwatch/msgs/sensor_msgs.hpp"
