<?xml version="1.0"?>
<package format="3">
  <name>overwatch_msgs</name>
  <version>0.1.0</version>
  <description>The topic types of overwatch: IDL in idl/ (the single source of truth), generated at
    build time for Fast DDS (fastddsgen) and Cyclone DDS (idlc), plus vendor-neutral C++ structs
    with the same layout.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <build_depend>fastddsgen</build_depend>
  <build_depend>cyclonedds-tools</build_depend>
  <depend>libfastrtps-dev</depend>
  <depend>libfastcdr-dev</depend>
  <depend>cyclonedds-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
