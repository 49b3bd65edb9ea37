<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS timing defaults of the deploy_planner processes on several machines
     (deploy_planner/nodes/dds.py, use_dds_profile: ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET or
     SYSTEM_DEFAULT, or ROS_STATIC_PEERS set; not used when FASTDDS_DEFAULT_PROFILES_FILE is already
     set). Transports and discovery stay rmw_fastrtps's; fastdds_profiles_loopback.xml is the
     profile of one machine and has the same data_writer profile.
     Fast DDS's default writer heartbeat period is 3 s, and a reliable writer learns that its
     readers hold a sample only after a heartbeat: a publish that waits for acknowledgement
     (a console's select, the planner's terminal status) took up to 3 s. Heartbeats every
     20 ms, sent only while a sample is unacknowledged, cost a few small packets. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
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
