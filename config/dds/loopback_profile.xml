<?xml version="1.0" encoding="UTF-8" ?>
<!--
  DDS participant profiles of the project. All traffic stays on this machine:
  no multicast locator anywhere, UDPv4 bound to 127.0.0.1, discovery through
  unicast initial peers on 127.0.0.1. servo::dds refuses a profile that breaks
  this (see common/dds/locality.cpp), and a file that fails to load.

  Domain id: <domainId> below, overridden by $SERVO_DDS_DOMAIN, overridden by
  ParticipantOptions::domain_id. Ports: Fast DDS's well-known ports for that
  domain (port 0 below), 7400 + 250 * domain + 10 + 2 * participant (+1 for
  user data).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>servo_loopback_shm</transport_id>
        <type>SHM</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <!-- Defaults are 512 KiB and 512 messages: a reader that pauses for
             ~0.2 s (a recorder, servo-launch's collector) then loses samples
             of the 1 kHz topics. Room for several seconds instead. -->
        <segment_size>8388608</segment_size>
        <port_queue_capacity>8192</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>servo_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Default is 4: a fifth participant would never be found. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <!-- The system default (208 KiB) holds ~0.15 s of the bus: a
             watcher starved that long loses samples. 4 MiB where the
             kernel allows it (net.core.rmem_max caps it silently). -->
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <!--
      Default: discovery over UDPv4 on 127.0.0.1, user data over shared memory.
      The metatraffic list is explicit (left empty, Fast DDS would add its
      multicast defaults). The default unicast list is deliberately left to
      Fast DDS: it then creates one unicast locator a transport, SHM and
      UDPv4 127.0.0.1, and local peers prefer SHM. Listing a UDPv4 locator
      here would make SHM carry nothing at all (Fast DDS 2.9 has no XML form
      for an SHM locator). Readers check the locators Fast DDS made.
    -->
    <participant profile_name="servo_loopback">
      <domainId>0</domainId>
      <rtps>
        <name>servo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_loopback_shm</transport_id>
          <transport_id>servo_loopback_udp</transport_id>
        </userTransports>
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

    <!--
      UDPv4 only, every locator explicit: for hosts where shared memory is
      unavailable, as the benchmark's comparison, and for the operator's
      tools (servoctl, role operator: service::participant_options).
      A tool runs as whichever user calls it (root, an admin), the services as
      theirs (servo): Fast DDS 2.9 cannot open another user's segment
      read-write, and a service handed a descriptor into one spins a core
      retrying shm_open (seen under systemd: servo-node's shared-memory
      listener at 100 % of a core at FIFO 70, its topics stalled until the
      watchdog killed it).
    -->
    <participant profile_name="servo_loopback_udp">
      <domainId>0</domainId>
      <rtps>
        <name>servo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_loopback_udp</transport_id>
        </userTransports>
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
