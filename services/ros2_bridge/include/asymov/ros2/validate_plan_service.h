// ValidatePlanService: the ROS 2 service asymov_msgs/srv/ValidatePlan (`ros2 service call
// /asymov/validate_plan asymov_msgs/srv/ValidatePlan ...`) over plain Fast DDS, with
// rmw_fastrtps_cpp's conventions: request topic rq/<namespace>/validate_planRequest, reply topic
// rr/<namespace>/validate_planReply, types asymov_msgs::srv::dds_::ValidatePlan_Request_/_Response_,
// the ROS 2 service QoS (RELIABLE, VOLATILE, KEEP_LAST 10), and the request identity carried out of
// band: each reply's related sample identity is the request's sample identity (its writer GUID
// replaced by the client's reply reader GUID when the client sent that in the request's related
// sample identity, as rmw_fastrtps clients do). Plans are checked by the independent validator on a
// thread of the service (never on a DDS thread). See docs/ros2.md.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <memory>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/ros2/topics.h"
#include "asymov/transport/participant.h"

namespace asymov::ros2 {

namespace internal {
struct ValidateEndpoints;
}

// The DDS topics of a service `name` under a namespace, as rmw_fastrtps names them.
std::string serviceRequestTopic(std::string_view ros_namespace, std::string_view name);
std::string serviceReplyTopic(std::string_view ros_namespace, std::string_view name);
inline constexpr const char* kValidatePlanService = "validate_plan";

class ValidatePlanService {
 public:
  static StatusOr<std::unique_ptr<ValidatePlanService>> create(
      std::shared_ptr<transport::Participant> participant, const Ros2Options& ros2 = {});
  ~ValidatePlanService();
  ValidatePlanService(const ValidatePlanService&) = delete;
  ValidatePlanService& operator=(const ValidatePlanService&) = delete;

  // Requests answered so far.
  std::size_t answered() const;
  // The GUIDs of its DDS reader and writer (for the node's entry in ros_discovery_info).
  std::vector<eprosima::fastrtps::rtps::GUID_t> readers() const;
  std::vector<eprosima::fastrtps::rtps::GUID_t> writers() const;

 private:
  explicit ValidatePlanService(std::shared_ptr<transport::Participant> participant);
  void run();

  std::shared_ptr<transport::Participant> participant_;
  std::unique_ptr<internal::ValidateEndpoints> endpoints_;
};

}  // namespace asymov::ros2
