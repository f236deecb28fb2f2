<?xml version="1.0"?>
<package format="3">
  <name>overwatch_netlab</name>
  <version>0.1.0</version>
  <description>The network laboratory of the DDS deployment: link plans (delay, jitter, loss,
    rate per robot link and direction), a userspace delayer on NFQUEUE, a UDP probe and a DDS
    round-trip tool. Driven by deploy/lib_netns.sh (docs/network.md).</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <depend>overwatch_dds</depend>
  <depend>overwatch_log</depend>
  <depend>libnetfilter-queue-dev</depend>
  <depend>libcli11-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <exec_depend>iptables</exec_depend>
  <exec_depend>iproute2</exec_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
