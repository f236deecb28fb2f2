<?xml version="1.0"?>
<package format="3">
  <name>overwatch_sim</name>
  <version>0.1.0</version>
  <description>Deterministic simulated arena for the bounding-overwatch behavior: skid-steer
    bases, sonar ring, pan-tilt RGB cameras, compass, odometry and line LADAR, each robot built
    from its robot config and offered as a robot::Robot (SimulatedRobot). Knows nothing of the
    behavior (no overwatch_core). No middleware.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <build_depend>overwatch_log</build_depend>  <!-- the benches only -->
  <depend>overwatch_util</depend>
  <depend>overwatch_robot</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
