<?xml version="1.0"?>
<package format="3">
  <name>overwatch_robot</name>
  <version>0.1.0</version>
  <description>The robot interface of overwatch: what a behavior needs of a robot (sensors in,
    commands out), the sensor and planar geometry types, and each robot's calibration (robot
    config YAML). An interface package: no implementation of any hardware; below
    overwatch_core, used by the simulator and the nodes alike.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>overwatch_util</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
