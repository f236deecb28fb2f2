<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Cyclone DDS configuration, loopback only (the shipped default).
  Nothing leaves this machine: the only interface is lo, multicast is off and discovery is
  unicast to 127.0.0.1. Cyclone still binds its sockets on 0.0.0.0 but sends only on lo.
  Loaded by overwatch_dds (ParticipantOptions::cyclonedds_config_file). See docs/dds.md.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- One index per participant on the host; unicast discovery probes 0..31. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
