<?xml version="1.0" encoding="UTF-8" ?>
<!--
  For other programs' Fast DDS participants on a machine the services run on
  (a monitor, ROS 2 with rmw_fastrtps, a script): point
  FASTRTPS_DEFAULT_PROFILES_FILE at this file and their default participant
  talks UDPv4 on 127.0.0.1 only, found through unicast peers on 127.0.0.1, as
  servoctl does (loopback_profile.xml's servo_loopback_udp).

  Not shared memory, on purpose. A writer pushing to a reader's shared-memory
  port takes that port's interprocess lock; a reader on the normal scheduler
  can be preempted holding it while the SCHED_FIFO control threads run on
  both cores, and the writers then wait for the tool. With 10 such readers
  joining a real-time run of a per-process system on shared memory
  (bench/faults/readers_join.py) a control thread was held 20-314 periods (a
  switch or a FAULT) in 4 of 14 runs; over UDPv4, in 0 of 11. The shipped
  per-process systems now run on UDPv4 alone; servo-node's publisher thread
  still uses shared memory, where a held write costs dropped samples. A tool
  that must use shared memory runs at the system's watcher_priority
  (SCHED_FIFO), as servo-recorder does.

  The profile names differ from loopback_profile.xml's, so a service started
  with this variable set still runs on its own named profile.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>servo_tool_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="servo_tool" is_default_profile="true">
      <domainId>0</domainId>
      <rtps>
        <name>servo_tool</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>servo_tool_udp</transport_id>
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
