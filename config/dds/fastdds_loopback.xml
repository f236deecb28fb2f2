<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Fast DDS profile, loopback only (the shipped default).
  Nothing leaves this machine: the only transports are shared memory and UDPv4 bound to
  127.0.0.1; discovery is unicast to 127.0.0.1 (no multicast). Loaded by overwatch_dds
  (ParticipantOptions::fastdds_profiles_file); the participant profile "overwatch_participant"
  is the one used. See docs/dds.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>overwatch_shm</transport_id>
        <type>SHM</type>
        <!-- Per participant (a file in /dev/shm). The default, 512 KiB, holds less than one
             640x480 RGB frame (900 KiB): fragments of a frame then find no room and are lost
             when the reader is a little late. 8 MiB holds several frames. -->
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>overwatch_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- 4 MiB (this host's net.core.rmem_max): the OS default (~208 KB) overflows with
             the ~1.3 KB fragments of a 640x480 RGB image sent by Cyclone DDS. -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <!-- Unicast discovery probes participant ids 0..31 on 127.0.0.1 (default: 0..3). -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="overwatch_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>overwatch_shm</transport_id>
          <transport_id>overwatch_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
