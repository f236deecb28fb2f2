<?xml version="1.0"?>
<package format="3">
  <name>overwatch_experiment</name>
  <version>0.1.0</version>
  <description>`overwatch experiment`: grids of missions over the in-process channel and over
    real DDS in network namespaces (delay, jitter, loss, rate, QoS variants), with runs.csv,
    a summary with Wilson intervals and PNG plots (docs/experiments.md).</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <exec_depend>overwatch_mission</exec_depend>
  <exec_depend>overwatch_dds</exec_depend>
  <exec_depend>overwatch_nodes</exec_depend>
  <exec_depend>overwatch_netlab</exec_depend>
  <exec_depend>python3</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>overwatch_mission</test_depend>
  <test_depend>overwatch_dds</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
