<?xml version="1.0"?>
<package format="3">
  <name>overwatch_core</name>
  <version>0.1.0</version>
  <description>The bounding-overwatch algorithm of ARL-MR-589: perception, sonar, protocol and the
    tick-driven behavior, on the robot interface's types and a robot's calibration. Pure C++ on
    OpenCV and Eigen; no middleware.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <build_depend>overwatch_log</build_depend>  <!-- the benches only -->
  <depend>overwatch_util</depend>
  <depend>overwatch_robot</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
