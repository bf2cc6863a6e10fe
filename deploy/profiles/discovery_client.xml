<?xml version="1.0" encoding="UTF-8" ?>
<!--
  discovery_client.xml — participant profile "asymov_participant_discovery_client" (transport mode
  "discovery-client"): discovery through a Fast DDS discovery server instead of multicast, for
  networks without multicast. TEMPLATE: the server below (id 0, 127.0.0.1:11811, started with
  "fastdds discovery -i 0 -l 127.0.0.1 -p 11811") is replaced at run time by option 'discovery-server'
  IP:PORT or ASYMOV_DISCOVERY_SERVER=IP:PORT (server id 0's GUID prefix is kept). Data flows over
  UDPv4 (and SHM on one host). Participant lease 2 s (announced every 0.5 s).
  Selected by option 'transport' discovery-client or ASYMOV_TRANSPORT=discovery-client.
  Profile "asymov_participant_discovery_client_udp" (transport "discovery-client-udp") is the same
  with data over UDPv4 only: hosts (or network namespaces, containers) that must not use SHM.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>asymov_client_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>asymov_client_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>asymov_client_udp_only</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="asymov_participant_discovery_client">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_client_shm</transport_id>
          <transport_id>asymov_client_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>
    <participant profile_name="asymov_participant_discovery_client_udp">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_client_udp_only</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
