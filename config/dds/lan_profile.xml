<?xml version="1.0" encoding="UTF-8" ?>
<!--
  DDS participant profiles for two hosts on a LAN: the rig host (the drive
  bridge or the simulated rig) and the control host (observer, controllers,
  supervisor, operator). Use with `network: lan` and a `security:` block in
  the system file (servo::dds refuses either profile otherwise).

  UDPv4 only, on one interface (whitelisted by its address), unicast only:
  no multicast locator anywhere, discovery through the two hosts' addresses
  as initial peers. No shared memory: the two hosts share nothing. Edit the
  addresses for a real LAN; these are the ones tests/security/two_hosts.sh
  gives its network namespaces. A discovery server (`fastdds discovery`) is
  accepted too: replace initialPeersList by a <discovery_config> CLIENT with
  the server's unicast locator.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>servo_lan_rig_host_udp</transport_id>
        <type>UDPv4</type>
        <!-- Fast DDS 2.9 names an interface by its address. -->
        <interfaceWhiteList>
          <address>10.231.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>servo_lan_control_host_udp</transport_id>
        <type>UDPv4</type>
        <!-- Fast DDS 2.9 names an interface by its address. -->
        <interfaceWhiteList>
          <address>10.231.0.2</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <!-- The rig host: this host is 10.231.0.1, the other 10.231.0.2. -->
    <participant profile_name="servo_lan_rig_host">
      <domainId>0</domainId>
      <rtps>
        <name>servo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_lan_rig_host_udp</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>10.231.0.1</address><port>0</port></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.231.0.1</address><port>0</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.231.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.231.0.2</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- The control host: this host is 10.231.0.2, the other 10.231.0.1. -->
    <participant profile_name="servo_lan_control_host">
      <domainId>0</domainId>
      <rtps>
        <name>servo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_lan_control_host_udp</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>10.231.0.2</address><port>0</port></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.231.0.2</address><port>0</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.231.0.2</address></udpv4></locator>
            <locator><udpv4><address>10.231.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
