<?xml version="1.0" encoding="UTF-8" ?>
<!--
  udp_only.xml — participant profile "asymov_participant_udp_only" (transport mode "udp-only"):
  UDPv4 only, no shared memory. Use it across containers or users that do not share /dev/shm
  (they discover each other but exchange no data over SHM). Multicast discovery, participant
  lease 2 s (announced every 0.5 s).
  Selected by option 'transport' udp-only or ASYMOV_TRANSPORT=udp-only.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>asymov_udp_only_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="asymov_participant_udp_only">
      <rtps>
        <builtin>
          <discovery_config>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_udp_only_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
