<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Fast DDS profile TEMPLATE for the network lab (the netns mode of deploy/launch_sim.sh,
  docs/network.md). Not used as is: deploy/lib_netns.sh renders one copy per lab namespace,
  @SELF@ becoming that namespace's lab address and the @PEER@ line repeated for every lab
  address (10.231.N.x: they exist only inside the lab's namespaces, which have no route out).

  - UDPv4 only, no shared memory: the namespaces share /dev/shm, and Fast DDS's SHM transport
    would join processes of different namespaces past the impaired links.
  - Bound to the namespace's own lab address. Processes of one namespace (a robot's bridge and
    behavior) reach each other at that address, which the kernel delivers over loopback: on-robot
    traffic never crosses the robot's link.
  - Unicast discovery to every lab address (no multicast), participant ids 0..7 per namespace.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>overwatch_udp_netns</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>@SELF@</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>8</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="overwatch_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>overwatch_udp_netns</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>@SELF@</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>@PEER@</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
