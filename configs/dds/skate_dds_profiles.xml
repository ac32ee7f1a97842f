<?xml version="1.0" encoding="UTF-8"?>
<!--
  Skate's Fast DDS 2.9 profiles. Loaded by skate::transport (libskate_transport); the file is
  found through $SKATE_DDS_PROFILES, then <exe>/../share/skate/configs/dds/, then the source
  tree's configs/dds/ (build tree only). The domain id is not set here: it comes from the robot
  config <dds domain="…">, a tool's domain option, or $SKATE_DDS_DOMAIN.

  Participant profiles (the robot config's <dds profile="…"> picks one):
    loopback  this host only; nothing leaves 127.0.0.1 (tests, demo, a sim on one machine).
              Fast DDS's default discovery multicasts on every interface, so it is replaced
              here by unicast discovery on 127.0.0.1 with the builtin transports switched off.
    lan       default Fast DDS transports (UDPv4 multicast discovery + SHM): host and HAL on
              different machines of one LAN.

  Endpoint profiles (the transport picks one per topic; it checks that a lockstep profile
  keeps RELIABLE / KEEP_LAST 1 / VOLATILE and refuses to run otherwise):
    lockstep_*  skate/robot_sensors, skate/joint_command
    stream_*    skate/ground_truth, skate/controller_status, skate/hal_status
    latched_*   skate/estop, skate/mode_request (a late joiner gets the last value)
    cmd_vel_*   rt/cmd_vel, QoS compatible with ROS 2 publishers and subscribers
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skate_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>skate_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Initial peers without a port reach participant ids 0..range-1 only (default 4):
             a test with a pair of processes per domain plus tools needs more. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>skate_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="loopback">
      <rtps>
        <builtin>
          <discovery_config>
            <!-- Participant lease: the backstop for a dead peer (liveliness on the lockstep
                 topics is much faster); the Fast DDS default is 20 s. -->
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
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
          <transport_id>skate_shm</transport_id>
          <transport_id>skate_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="lan">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- LAN over UDP only, no SHM: skate-hal and skate-host, which must survive a peer killed
         mid-write (Fast DDS 2.9's shared-memory paths throw when a peer dies holding a lock). -->
    <participant profile_name="lan_udp_only">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>skate_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Loopback over UDP only, no SHM: skate-hal and skate-host (see lan_udp_only), and the
         benchmark's transport comparison. -->
    <participant profile_name="loopback_udp_only">
      <rtps>
        <builtin>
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
          <transport_id>skate_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Lockstep: the newest sample only, every one delivered (RELIABLE), nothing replayed to a
         late joiner (VOLATILE). The heartbeat period is 5 ms instead of 3 s so that a lost
         datagram costs one heartbeat, not a 3 s stall. MANUAL_BY_TOPIC liveliness with a
         100 ms lease reports a dead peer in ~100 ms; the transport asserts it on each publish
         and from a timer while the writer is idle. -->
    <data_writer profile_name="lockstep_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </lease_duration>
        </liveliness>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="lockstep_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </lease_duration>
        </liveliness>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!-- Status and ground truth: every sample wanted by a recorder, a short queue absorbs its
         hiccups. -->
    <data_writer profile_name="stream_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="stream_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!-- E-stop and mode: state, not a stream; a reader that joins late still gets it. -->
    <data_writer profile_name="latched_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </heartbeatPeriod>
      </times>
    </data_writer>

    <data_reader profile_name="latched_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- rt/cmd_vel: the writer offers what ROS 2's default QoS requests (RELIABLE, VOLATILE,
         depth 10); the reader requests BEST_EFFORT so that it matches reliable and best-effort
         ROS 2 publishers alike. -->
    <data_writer profile_name="cmd_vel_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>10</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>

    <data_reader profile_name="cmd_vel_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>


    <!-- ROS 2's default QoS (rclcpp QoS(10): RELIABLE, VOLATILE, KEEP_LAST 10): rt/odom, rt/joint_states. A reliable writer matches reliable and best-effort ROS 2 readers. -->
    <data_writer profile_name="ros2_default_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>10</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ros2_default_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>10</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- tf2's TransformBroadcaster QoS (DynamicBroadcasterQoS: RELIABLE, VOLATILE, KEEP_LAST 100): rt/tf. -->
    <data_writer profile_name="ros2_tf_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>100</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ros2_tf_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>100</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- ROS 2's SensorDataQoS (BEST_EFFORT, VOLATILE, KEEP_LAST 5): rt/imu. A ROS 2 reader must ask best effort (rviz2: Reliability Policy Best Effort; ros2 topic echo does by default for sensor data). -->
    <data_writer profile_name="ros2_sensor_data_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>5</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ros2_sensor_data_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>5</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
