<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile of the deploy_planner processes on one machine (deploy_planner/nodes/dds.py,
     use_dds_profile: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, unset or OFF, no ROS_STATIC_PEERS;
     not used when FASTDDS_DEFAULT_PROFILES_FILE is already set). docs/operations.md, "Network
     exposure".

     Every socket is bound to 127.0.0.1: UDPv4 only on the loopback interface (allowlist) and the
     shared-memory transport (the fast path between processes of one machine); Fast DDS's builtin
     transports (UDPv4 on every interface) are off. rmw_fastrtps adds an unrestricted UDPv4
     transport of its own in LOCALHOST mode, so use_dds_profile runs the process with
     SYSTEM_DEFAULT and this profile holds what LOCALHOST sets: discovery by unicast to 127.0.0.1
     (no multicast locator), up to 32 participants per domain on the machine.

     The data_writer profile is the one of fastdds_profiles.xml (20 ms heartbeats). -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>deploy_planner_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>deploy_planner_loopback_udp</transport_id>
        <type>UDPv4</type>
        <!-- participants tried per initial peer: the ports of participant ids 0..31 -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="deploy_planner_loopback_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <!-- a SIGKILLed process leaves no goodbye: its readers stay matched (and a reliable
               publish waiting for every ack waits for them) until its lease ends. Fast DDS's
               default is 20 s; on one machine 5 s, with an announcement every second, is ample -->
          <discovery_config>
            <leaseDuration>
              <sec>5</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
          <!-- a unicast metatraffic locator and no multicast one: no multicast socket (it would be
               bound to 0.0.0.0); the port is the participant's own -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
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
        <userTransports>
          <transport_id>deploy_planner_shm</transport_id>
          <transport_id>deploy_planner_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <data_writer profile_name="deploy_planner_writer" is_default_profile="true">
      <times>
        <heartbeat_period>
          <sec>0</sec>
          <nanosec>20000000</nanosec>
        </heartbeat_period>
      </times>
    </data_writer>
  </profiles>
</dds>
