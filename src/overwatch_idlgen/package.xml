<?xml version="1.0"?>
<package format="3">
  <name>overwatch_idlgen</name>
  <version>0.1.0</version>
  <description>The generator of overwatch's per-type DDS glue: an idlc generator plugin that
    writes, from the IDL, the vendor-neutral structs, both vendors' conversions and binding
    tables, the topic-type list, test sample makers and ROS 2 .msg definitions; and the CMake
    functions of the IDL build.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>cyclonedds-dev</depend>
  <depend>libssl-dev</depend>
  <exec_depend>cyclonedds-tools</exec_depend>
  <exec_depend>fastddsgen</exec_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
