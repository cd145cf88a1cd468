<?xml version="1.0" encoding="UTF-8"?>
<!-- natlm team profile: summaries and colour bands to teammates. Unicast to configured peers,
     no multicast, best effort. The defaults stay on 127.0.0.1 (a simulated team on one host).
     For a real team, replace the addresses below by the robots' addresses, e.g. 10.0.<team>.<player>:
     one <locator> per teammate in initialPeersList, and this robot's own address in the
     interfaceWhiteList and the unicast locator lists. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>natlm_team_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="natlm_team">
      <rtps>
        <name>natlm_team</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>natlm_team_udp</transport_id></userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
            <leaseDuration><sec>10</sec><nanosec>0</nanosec></leaseDuration>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="natlm_team_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_writer>
    <data_reader profile_name="natlm_team_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_reader>
  </profiles>
</dds>
