<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's default DDS participant profile: all traffic stays on this
  machine. Shared memory carries data between local participants; UDPv4 is
  bound to 127.0.0.1 only and carries discovery (unicast initial peers, no
  multicast anywhere). Every locator is written out because, with the
  interface whitelist, Fast DDS 2.9 creates no UDP locator on its own, and
  any list left empty would be filled with its multicast defaults.
  The domain id is chosen by the code (SERVO_DDS_DOMAIN or a parameter).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>servo_loopback_shm</transport_id>
        <type>SHM</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>servo_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Default is 4: a fifth participant would never be found. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="servo_loopback">
      <rtps>
        <name>servo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_loopback_shm</transport_id>
          <transport_id>servo_loopback_udp</transport_id>
        </userTransports>
        <!-- Port 0: Fast DDS computes the well-known port from domain and participant id. -->
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
              <port>0</port>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
                <port>0</port>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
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
