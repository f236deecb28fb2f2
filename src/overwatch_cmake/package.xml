<?xml version="1.0"?>
<package format="3">
  <name>overwatch_cmake</name>
  <version>0.1.0</version>
  <description>Shared CMake helpers for the overwatch packages: warnings, C++ standard, sanitizers.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <export><build_type>cmake</build_type></export>
</package>
