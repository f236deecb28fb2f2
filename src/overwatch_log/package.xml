<?xml version="1.0"?>
<package format="3">
  <name>overwatch_log</name>
  <version>0.1.0</version>
  <description>The one logger of every overwatch executable: spdlog, levels, --log-level, the
    node name in each line.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>spdlog</depend>
  <depend>cli11</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
