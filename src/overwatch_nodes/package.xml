<?xml version="1.0"?>
<package format="3">
  <name>overwatch_nodes</name>
  <version>0.1.0</version>
  <description>The DDS deployment of the bounding-overwatch mission: the world process, one
    bridge per robot (its robot::Robot behind DDS topics), one behavior node per robot, the map
    server. Thin executables over small libraries; the robot's (behavior, bridge) link no simulator.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>overwatch_util</depend>
  <depend>overwatch_log</depend>
  <depend>overwatch_robot</depend>
  <depend>overwatch_core</depend>
  <depend>overwatch_sim</depend>
  <depend>overwatch_msgs</depend>
  <depend>overwatch_dds</depend>
  <depend>libcli11-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>libspdlog-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
