// ROS 2 default QoS profiles (rmw_qos_profile_default, and its transient-local variant).
#include "internal/ros2_qos.h"

#include <cstdint>

namespace asymov::ros2::internal {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr std::uint32_t kHeartbeatPeriodNs = 100'000'000;

template <typename Qos>
void applyRosDefaults(Qos& qos, Latching latching) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = latching == Latching::kTransientLocal ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = latching == Latching::kTransientLocal ? 1 : kRosDefaultDepth;
  // Unbounded (string / sequence) samples: let the history grow its buffers.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

}  // namespace

fdds::DataWriterQos rosWriterQos(Latching latching) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  applyRosDefaults(qos, latching);
  // Heartbeat unacknowledged samples every 100 ms (Fast DDS default: 3 s). A Cyclone DDS reader that
  // has not yet seen a heartbeat of this writer drops a sample that arrives in fragments (> 64 kB);
  // a prompt heartbeat after the first sample puts it in sync (docs/ros2.md, "Cyclone DDS").
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, kHeartbeatPeriodNs);
  // Fast DDS-only data sharing would bypass nothing a ROS node needs; keep the plain RTPS path.
  qos.data_sharing().off();
  return qos;
}

fdds::DataReaderQos rosReaderQos(Latching latching) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  applyRosDefaults(qos, latching);
  qos.data_sharing().off();
  return qos;
}

}  // namespace asymov::ros2::internal
