<?xml version="1.0" encoding="UTF-8"?>
<!-- natlm team profile: summaries and colour bands to teammates. Unicast to configured peers,
     no multicast. The defaults stay on 127.0.0.1 (a simulated team on one host).
     For a real team, replace the addresses below by the robots' addresses, e.g. 10.0.<team>.<player>:
     one <locator> per teammate in initialPeersList, and this robot's own address in the
     interfaceWhiteList and the unicast locator lists, and name natlm_team in the runtime config's
     allow_network_profile (DdsBus refuses a non-loopback allowlist otherwise). -->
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

    <!-- As the local profiles: the writer offers reliable, keep last 1 and a deadline of 20 s (two of
         the summary's 10 s heartbeats; on-demand samples such as colour bands miss it without
         effect), so best-effort and reliable readers, with or without a deadline up to 20 s, match;
         natlm's reader asks for best effort and no deadline (a stock writer matches). -->
    <data_writer profile_name="natlm_team_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>20</sec><nanosec>0</nanosec></period></deadline>
      </qos>
    </data_writer>
    <data_reader profile_name="natlm_team_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_reader>
  </profiles>
</dds>
