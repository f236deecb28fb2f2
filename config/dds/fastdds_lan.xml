<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Fast DDS profile for real robots on a LAN. NOT the default: the shipped default is
  fastdds_loopback.xml. Use it with OVERWATCH_DDS=fastdds OVERWATCH_DDS_CONFIG=<this file>
  after editing every line marked CHANGE ME. docs/dds.md explains the choices.

  - One named interface: UDP is bound to the robot's radio interface (wlan0 on the robots,
    given by its address; Fast DDS 2.9 whitelists addresses, not names) plus 127.0.0.1 for the
    robot's own processes. Shared memory still carries same-host traffic.
  - Unicast discovery to the listed peers: no multicast (radios handle it badly, and it would
    flood every segment the robots are on). List every host that runs a participant.
  - For the Fast DDS discovery server instead, see fastdds_lan_discovery_server.xml.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>overwatch_lan_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>overwatch_lan_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>192.168.50.14</address>  <!-- CHANGE ME: this robot's wlan0 address -->
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <!-- Participant ids probed on each peer host: up to 8 DDS processes per host. -->
        <maxInitialPeersRange>8</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="overwatch_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>overwatch_lan_shm</transport_id>
          <transport_id>overwatch_lan_udp</transport_id>
        </userTransports>
        <builtin>
          <initialPeersList>
            <!-- CHANGE ME: every host with overwatch participants, this one included. -->
            <locator><udpv4><address>192.168.50.14</address></udpv4></locator>  <!-- r4 -->
            <locator><udpv4><address>192.168.50.15</address></udpv4></locator>  <!-- r5 -->
            <locator><udpv4><address>192.168.50.10</address></udpv4></locator>  <!-- map server -->
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
