<?xml version="1.0"?>
<package format="3">
  <name>overwatch_bag</name>
  <version>0.1.0</version>
  <description>Mission bags: an MCAP writer and reader written from the public MCAP specification,
    with rosbag2's conventions for ROS 2 bags (profile ros2, ros2msg schemas, cdr messages).
    No DDS dependency.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>overwatch_log</depend>
  <depend>libcli11-dev</depend>
  <depend>zlib</depend>
  <depend>libzstd-dev</depend>
  <depend>liblz4-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <test_depend>nodejs</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
