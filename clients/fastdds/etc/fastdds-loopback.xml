<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 on one host without multicast (lo has no MULTICAST flag),
     the counterpart of server/etc/cyclonedds-loopback.xml.

     Use: FASTRTPS_DEFAULT_PROFILES_FILE=/path/to/this/file trishake-fastdds ...
     trishake-fastdds creates its participant from the profile "trishake"
     (it is also the default profile, for other Fast DDS programs).

     - initial peers 127.0.0.1: Fast DDS otherwise announces itself by
       multicast only, and a Cyclone participant that misses it re-announces
       only every few seconds. maxInitialPeersRange covers the participant
       indices Cyclone hands out (MaxAutoParticipantIndex 100 there).
     - UDPv4 only, on 127.0.0.1: no shared-memory transport (Cyclone talks
       UDP anyway; trishake does not need it between Fast DDS processes).
     - 4 MB socket buffers (net.core.rmem_max / wmem_max here are 4194304):
       with the defaults a 1.6 MB sample from Cyclone took 0.8-1.6 s instead
       of 10-30 ms. The other way, a request with a record (4.8 MB for 60 s
       at 10 kHz) leaves in one burst of 64 KB fragments: the daemon's
       Cyclone needs a receive buffer as large (SocketReceiveBufferSize in
       server/etc/cyclonedds-loopback.xml), and trishake-fastdds turns off
       the heartbeats piggybacked between them (README, "Large samples"). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>trishake_udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>100</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="trishake" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>trishake_udp_loopback</transport_id>
        </userTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <builtin>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
