<?xml version="1.0" encoding="UTF-8"?>
<!-- natlm local profiles: one robot's modules talking to each other (heading -> filter).
     Loaded by explicit path (DdsBusOptions::profile_files). Everything stays on this host:
     shared memory, or UDPv4 restricted to 127.0.0.1 with unicast discovery; the builtin transports
     (multicast on every interface) are off, and DdsBus refuses a participant that uses them.
     Profiles:
       natlm_local_shm / natlm_local_udp      participants (SHM only / UDP loopback only)
       natlm_sensor_writer / _reader          natlm/heading: best effort, keep last 1, deadline 66 ms
                                              (two frames at 30 Hz)
       natlm_state_writer / _reader           natlm/pose: best effort, keep last 1, deadline 200 ms
       natlm_reliable_writer / _reader        logging and tests: reliable, keep last 1000 -->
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

    <data_writer profile_name="natlm_sensor_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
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
        <deadline><period><sec>0</sec><nanosec>66000000</nanosec></period></deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="natlm_state_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
      </qos>
    </data_writer>
    <data_reader profile_name="natlm_state_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
      </qos>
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
