<?xml version="1.0" encoding="UTF-8" ?>
<!--
  default.xml — participant profile "asymov_participant_default" (transport mode "shm+udp", the
  default): shared memory between processes of one host, UDPv4 to other hosts, multicast discovery.
  Participant lease 2 s (announced every 0.5 s) instead of Fast DDS's 20 s, so a crashed peer is
  removed quickly. SHM segment 4 MiB so large request batches fit.
  Selected by option 'transport' shm+udp or ASYMOV_TRANSPORT=shm+udp.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>asymov_default_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>asymov_default_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="asymov_participant_default">
      <rtps>
        <builtin>
          <discovery_config>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_default_shm</transport_id>
          <transport_id>asymov_default_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
