<?xml version="1.0"?>
<package format="3">
  <name>overwatch_util</name>
  <version>0.1.0</version>
  <description>What every overwatch package shares and that knows nothing of robots: the typed
    error of options' Validate(), range checks, configuration-file errors and YAML fields that
    name file, key and value, and multi-rate scheduling on integer nanoseconds.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
