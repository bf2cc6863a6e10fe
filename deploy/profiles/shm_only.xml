<?xml version="1.0" encoding="UTF-8" ?>
<!--
  shm_only.xml — participant profile "asymov_participant_shm_only" (transport mode "shm-only"):
  shared memory only (discovery included), so only processes of this host that share /dev/shm
  see each other. Participant lease 2 s (announced every 0.5 s). SHM segment 4 MiB.
  Selected by option 'transport' shm-only or ASYMOV_TRANSPORT=shm-only.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>asymov_shm_only_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="asymov_participant_shm_only">
      <rtps>
        <builtin>
          <discovery_config>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>asymov_shm_only_shm</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
