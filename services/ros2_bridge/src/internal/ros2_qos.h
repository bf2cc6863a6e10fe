// ROS 2 default QoS for Fast DDS endpoints, set explicitly (native Fast DDS defaults differ):
// RELIABLE, KEEP_LAST 10, VOLATILE; "latched" topics TRANSIENT_LOCAL with KEEP_LAST 1.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace asymov::ros2::internal {

inline constexpr int kRosDefaultDepth = 10;

enum class Latching { kVolatile, kTransientLocal };

eprosima::fastdds::dds::DataWriterQos rosWriterQos(Latching latching);
eprosima::fastdds::dds::DataReaderQos rosReaderQos(Latching latching);

}  // namespace asymov::ros2::internal
