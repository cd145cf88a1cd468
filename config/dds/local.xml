<?xml version="1.0" encoding="UTF-8"?>
<!-- natlm local profiles: one robot's modules talking to each other (heading -> filter), and any
     other program on this host that wants natlm's topics (docs/topics.md, "Connect your own
     program"). Loaded by explicit path (DdsBusOptions::profile_files), or by a stock Fast DDS program
     through FASTRTPS_DEFAULT_PROFILES_FILE (natlm_local is the default participant profile).
     Everything stays on this host: shared memory, and UDPv4 restricted to 127.0.0.1 with unicast
     discovery; the builtin transports (multicast on every interface) are off, and DdsBus refuses a
     participant that uses them or a UDP transport without a loopback allowlist.
     Profiles:
       natlm_local                            participant: SHM and UDP on 127.0.0.1 (the default)
       natlm_local_shm / natlm_local_udp      participants: SHM only / UDP loopback only
       natlm_sensor_writer / _reader          natlm/heading: writer reliable, keep last 1, deadline
                                              66 ms (two frames at 30 Hz); reader best effort
       natlm_state_writer / _reader           natlm/pose: the same, deadline 200 ms
       natlm_reliable_writer / _reader        logging and tests: reliable, keep last 1000
       natlm_frame_writer / _reader           natlm/camera (frames up to 2.4 MB): keep last 1, memory
                                              allocated as frames arrive and reused -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>natlm_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>        <!-- bytes: bursts of 1.5 kB samples -->
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>natlm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>  <!-- participants per host reachable by initial peers -->
      </transport_descriptor>
    </transport_descriptors>

    <!-- SHM for natlm's own processes and UDP on 127.0.0.1 for everyone else: a stock participant on
         this host finds it through the initial peer 127.0.0.1 (or by loading this file), natlm's
         own announcements reach the unicast discovery ports 7410 + 250 * domain + 2 * id of
         participant ids 0..31 on 127.0.0.1. -->
    <participant profile_name="natlm_local" is_default_profile="true">
      <rtps>
        <name>natlm_local</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>natlm_shm</transport_id>
          <transport_id>natlm_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
            <leaseDuration><sec>2</sec><nanosec>0</nanosec></leaseDuration>
          </discovery_config>
          <!-- unicast discovery over UDP on 127.0.0.1; data on every transport (SHM first on this host) -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="natlm_local_shm">
      <rtps>
        <name>natlm_local_shm</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>natlm_shm</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <!-- announce every 250 ms: bounds the time to discover a late peer -->
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
            <leaseDuration><sec>2</sec><nanosec>0</nanosec></leaseDuration>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="natlm_local_udp">
      <rtps>
        <name>natlm_local_udp</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>natlm_udp_loopback</transport_id></userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
            <leaseDuration><sec>2</sec><nanosec>0</nanosec></leaseDuration>
          </discovery_config>
          <!-- unicast discovery only: no multicast locator at all -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Writers offer what any reader may ask: reliable (a best-effort reader matches too), keep
         last 1 (the newest sample wins; write() never blocks), a finite deadline (a reader that asks
         for one up to this period matches). Readers ask for the least they need: best effort, no
         deadline (a stock writer, deadline infinite, matches); staleness is the receiver's measure
         (stale_after_ms of the runtime config, TopicStats::deadline_missed). -->
    <data_writer profile_name="natlm_sensor_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>66000000</nanosec></period></deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="natlm_sensor_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="natlm_state_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
      </qos>
    </data_writer>
    <data_reader profile_name="natlm_state_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
    </data_reader>

    <!-- Camera frames: large, so no preallocated pool of the type's bound (2.4 MB) per sample;
         buffers are allocated for the first frames and reused after. A reader that falls behind
         sees the newest frame. -->
    <data_writer profile_name="natlm_frame_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="natlm_frame_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="natlm_reliable_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <!-- heartbeat every 100 ms (default 3 s): losses are repaired and acknowledgments complete fast -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="natlm_reliable_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
