<?xml version="1.0" encoding="UTF-8" ?>
<!--
  static_peers.xml — participant profile "asymov_participant_static_peers" (transport mode
  "static-peers"): UDPv4 only, discovery by unicast announcements to a fixed list of hosts, for
  networks without multicast and without a discovery server (and to reach Cyclone DDS / ROS 2 peers
  configured with static peers). The hosts come from option 'peers' IP,IP,... or ASYMOV_PEERS (list every
  host of the team, this one included); each address is expanded to the unicast discovery ports of
  the first 16 participants of the domain on that host (maxInitialPeersRange). Participant lease 2 s
  (announced every 0.5 s). No multicast at all.
  Selected by option 'peers', option 'transport' static-peers or ASYMOV_TRANSPORT=static-peers.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>asymov_static_peers_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="asymov_participant_static_peers">
      <rtps>
        <builtin>
          <discovery_config>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <!-- A unicast metatraffic locator with null address and port 0 (the well-known port of this
               participant id): no multicast locators are created, so discovery is unicast only. -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4/></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_static_peers_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
