<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on a lab network with multicast: SPDP discovery by
     multicast on ONE interface, data by unicast (and multicast where a topic
     has several readers). A site sets the interface the bench network is on
     (name="eth1", or address="10.231.0.0/24"-style: the interface's address)
     and nothing else. Every participant of the domain uses the same file.
     Use with CYCLONEDDS_URI=file:///etc/trishake/cyclonedds.xml (for the
     service: a CYCLONEDDS_URI=... line in /etc/trishake/trishaked.env). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <!-- The one interface DDS uses: it binds, sends and joins groups
             there only, so no traffic leaves on another interface. -->
        <NetworkInterface name="${TRISHAKE_DDS_IFACE:-eth0}" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <!-- Multicast stays on the lab segment: routers do not forward it. -->
      <MulticastTimeToLive>1</MulticastTimeToLive>
    </General>
  </Domain>
</CycloneDDS>
