<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Fast DDS profile for real robots on a LAN, discovery through a Fast DDS discovery
  server. NOT the default (see fastdds_loopback.xml). Edit the lines marked CHANGE ME.

  Every Fast DDS participant is a CLIENT of one server, which must run somewhere on the LAN,
  e.g. on the map-server host (Debian package fastdds-tools):
      fastdds discovery -i 0 -l 192.168.50.10 -p 11811
  Discovery traffic then goes to the server only (no multicast, no peer lists to keep in sync),
  and the server outlives robots that come and go.
  Caveat: Cyclone DDS cannot be a discovery-server client. For a mixed-vendor deployment use
  unicast peers instead (fastdds_lan.xml and cyclonedds_lan.xml).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>overwatch_ds_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>overwatch_ds_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>192.168.50.14</address>  <!-- CHANGE ME: this robot's wlan0 address -->
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="overwatch_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>overwatch_ds_shm</transport_id>
          <transport_id>overwatch_ds_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- The prefix of server id 0 (fastdds discovery -i 0). -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>192.168.50.10</address>  <!-- CHANGE ME: the server host -->
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
