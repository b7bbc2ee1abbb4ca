<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on a network without multicast (or where it is not
     wanted): discovery by unicast to a fixed list of peers, each host of
     the domain (daemons and clients). A site lists every host's address in
     Peers (its own may be listed too) and sets the interface; every host
     uses the same file. ParticipantIndex auto: several participants on one
     host get distinct ports, and MaxAutoParticipantIndex bounds how many a
     host may run (each peer is probed on that many ports). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${TRISHAKE_DDS_IFACE:-eth0}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <!-- Replace with the lab's hosts. -->
        <Peer address="${TRISHAKE_DDS_PEER1:-10.231.0.1}"/>
        <Peer address="${TRISHAKE_DDS_PEER2:-10.231.0.2}"/>
        <Peer address="${TRISHAKE_DDS_PEER3:-10.231.0.3}"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
