<?xml version="1.0"?>
<package format="3">
  <name>overwatch_report</name>
  <version>0.1.0</version>
  <description>overwatch_deploy_report: the report of one DDS deployment run, in the format of
    `overwatch mission`, from the world's truth log and each behavior node's log, replayed into
    overwatch_mission's metrics.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>overwatch_log</depend>
  <depend>overwatch_sim</depend>
  <depend>overwatch_mission</depend>
  <depend>overwatch_nodes</depend>
  <depend>overwatch_dds</depend>
  <depend>libcli11-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
