<?xml version="1.0" encoding="UTF-8"?>
<!--
  overwatch: Cyclone DDS configuration TEMPLATE for the network lab (the netns mode of deploy/launch_sim.sh,
  docs/network.md). Not used as is: deploy/lib_netns.sh renders one copy per lab
  namespace, the @PEER@ line repeated for every lab address (10.231.N.x: they exist only inside
  the lab's namespaces, which have no route out).

  - The one interface is ow0, the namespace's end of its lab link (in the base namespace: the
    lab's bridge). Multicast off: discovery is unicast to every lab address.
  - Processes of one namespace reach each other at its own address, which the kernel delivers
    over loopback: on-robot traffic never crosses the robot's link.
  - Cyclone has no shared memory without iceoryx (not configured): all traffic is UDP.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="ow0" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="@PEER@"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
