<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on one host without multicast (lo has no MULTICAST flag):
     unicast discovery to 127.0.0.1, participant indices assigned
     automatically. Use with CYCLONEDDS_URI=file:///path/to/this/file. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
