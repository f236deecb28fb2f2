<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Cyclone DDS configuration for real robots on a LAN. NOT the default: the shipped
  default is cyclonedds_loopback.xml. Use it with OVERWATCH_DDS=cyclonedds
  OVERWATCH_DDS_CONFIG=<this file> after editing every line marked CHANGE ME.

  - One named interface: the robot's radio (wlan0). Cyclone uses loopback for its own host's
    traffic anyway.
  - Unicast discovery to the listed peers, multicast off (radios handle it badly).
  - Large samples: a 4 MB receive buffer (needs net.core.rmem_max >= 4194304).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="wlan0" multicast="false"/>  <!-- CHANGE ME: the radio -->
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Up to 8 DDS processes per host. -->
      <MaxAutoParticipantIndex>7</MaxAutoParticipantIndex>
      <Peers>
        <!-- CHANGE ME: every host with overwatch participants, this one included. -->
        <Peer address="192.168.50.14"/>  <!-- r4 -->
        <Peer address="192.168.50.15"/>  <!-- r5 -->
        <Peer address="192.168.50.10"/>  <!-- map server -->
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
