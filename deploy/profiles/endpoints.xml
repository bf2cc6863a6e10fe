<?xml version="1.0" encoding="UTF-8" ?>
<!--
  endpoints.xml — QoS of every asymov DDS endpoint, loaded by asymov::transport::ParticipantFactory
  together with one participant file (default.xml, udp_only.xml, shm_only.xml, discovery_client.xml).

  asymov_rpc_writer / asymov_rpc_reader: request/reply work streams (RpcClient, RpcServer). RELIABLE,
    VOLATILE, KEEP_ALL (KEEP_LAST drops samples in bursts, see docs/dependencies.md), AUTOMATIC
    liveliness with a 1 s lease so a client notices a dead server (-> UNAVAILABLE) within ~1-2 s.
    Writers heartbeat every 10 ms (Fast DDS's default is 3 s): a reliable writer keeps each sample
    until its readers acknowledge it, and a reply history of hundreds of samples made every write
    slow (docs/transport.md, "Latency").
  asymov_presence_writer / asymov_presence_reader: worker announcements on "asymov/presence". RELIABLE,
    TRANSIENT_LOCAL + KEEP_LAST 1 per worker instance (late joiners see the current workers),
    AUTOMATIC liveliness lease 1 s (loss detection).
  A reader's requested lease must be >= the writer's offered lease or they do not match.
  Profiles of the same name in FASTRTPS_DEFAULT_PROFILES_FILE (loaded first) take precedence.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="asymov_rpc_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>2</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="asymov_rpc_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
    <data_writer profile_name="asymov_presence_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="asymov_presence_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>
