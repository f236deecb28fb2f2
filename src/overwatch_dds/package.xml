<?xml version="1.0"?>
<package format="3">
  <name>overwatch_dds</name>
  <version>0.1.0</version>
  <description>DDS for overwatch: typed writers and readers over the overwatch_msgs structs,
    named QoS profiles, status events, message conversions, on Fast DDS or Cyclone DDS chosen at
    run time (OVERWATCH_DDS), interoperating on the wire.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <build_depend>overwatch_idlgen</build_depend>
  <depend>overwatch_msgs</depend>
  <depend>overwatch_robot</depend>
  <depend>overwatch_core</depend>
  <depend>overwatch_log</depend>
  <depend>libfastrtps-dev</depend>
  <depend>cyclonedds-dev</depend>
  <depend>libspdlog-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>libcli11-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
