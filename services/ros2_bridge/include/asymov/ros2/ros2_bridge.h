// Ros2Bridge: asymov as ROS 2 nodes see it, over plain Fast DDS (no ROS 2 install needed). Publishes
// the scene and the plan for RViz 2 (visualization_msgs/MarkerArray, nav_msgs/Path per robot),
// progress and results (asymov_msgs), and accepts asymov_msgs/PlanRequest from any ROS 2 node or DDS
// vendor (tested against Cyclone DDS). Wire names, types, QoS and the request protocol: docs/ros2.md.
//
// Every endpoint: ROS 2 topic and type names (topics.h; types pkg::msg::dds_::Name_), unkeyed types,
// no partitions, QoS set explicitly: RELIABLE, KEEP_LAST 10, VOLATILE — except the scene markers,
// plan markers and robot paths, which are TRANSIENT_LOCAL with KEEP_LAST 1 (late joiners such as
// RViz 2 get the last scene and the last plan).
//
// Serving a request, recommended order (tests/ros2_interop's harness follows it):
//   onPlanRequest(queue it)  ->  planning thread: publishScene(scene), waitForRequester(request, 5 s),
//   publishAccepted(id), publishProgress(...) while planning, publishPlan(plan) if solved,
//   publishResult(result).
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"
#include "asymov/plan/plan_file.h"
#include "asymov/ros2/messages.h"
#include "asymov/ros2/topics.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/transport_options.h"

namespace asymov::ros2 {

namespace internal {
struct BridgeEndpoints;
}

// Thread safe: every method may be called from any thread. Handlers run on a DDS listener thread.
class Ros2Bridge {
 public:
  using PlanRequestHandler = std::function<void(const PlanRequestMsg&)>;

  // Creates the bridge's writers and its request reader on `participant` (kept alive by the bridge).
  // The participant's publisher and subscriber must have no partition (ParticipantFactory's have
  // none). A participant with shared memory is fine for Fast DDS peers; Cyclone DDS / ROS 2 nodes
  // with rmw_cyclonedds talk UDP, so prefer TransportMode::kUdpOnly when they are on this host.
  // Topics under ros2.ros_namespace, poses in ros2.frame_id (checked: checkRos2Options).
  static StatusOr<std::unique_ptr<Ros2Bridge>> create(std::shared_ptr<transport::Participant> participant,
                                                      const Ros2Options& ros2 = {});
  // Same on a participant of its own (ParticipantFactory::create(options, name)).
  static StatusOr<std::unique_ptr<Ros2Bridge>> create(const transport::TransportOptions& options,
                                                      const std::string& name = "asymov_ros2_bridge",
                                                      const Ros2Options& ros2 = {});
  ~Ros2Bridge();
  Ros2Bridge(const Ros2Bridge&) = delete;
  Ros2Bridge& operator=(const Ros2Bridge&) = delete;

  // Publishes a new scene and clears the last plan:
  //  1. each scene robot's path topic gets a one-pose path at its initial pose (this creates the path
  //     writers: ROS 2 subscribers matched from then on get the plan's paths live, VOLATILE ones too);
  //  2. kPlanMarkersTopic gets a lone DELETEALL;
  //  3. kSceneMarkersTopic gets one MarkerArray: a DELETEALL, then obstacles (ns "obstacles"), objects
  //     (ns "objects") and robots (ns "robots") at their initial poses as CUBE / CYLINDER / SPHERE /
  //     MESH_RESOURCE markers, and regions (ns "regions") as flat translucent CUBEs; in the frame of
  //     the options, stamped with the wall clock.
  // Call it when a request is accepted, before planning, so readers are in sync when the plan comes.
  Status publishScene(const geometry::Scene& scene);

  // robotPathTopic(robot) for every robot of the plan (a nav_msgs/Path of robotPaths(plan); a writer
  // created here, for a robot publishScene did not announce, may miss VOLATILE readers), then
  // kPlanMarkersTopic: a DELETEALL marker, a LINE_STRIP per robot path (ns "paths"), the objects'
  // shapes at their final placement (ns "placements") and the goal regions (ns "goals"). Stamps in ROS
  // time: plan time 0 is the wall clock now (the paths' and markers' header stamp), each pose is
  // stamped at that plus its plan time.
  Status publishPlan(const plan::PlanFile& plan);

  // A small PlanResult (status "ACCEPTED", exit_code kAcceptedExitCode) for a request taken: the
  // requester knows it is being planned, and its result reader gets this writer's heartbeat before
  // the large answer (a fresh Cyclone DDS reader may drop a fragmented first sample; docs/ros2.md).
  // Written twice, the second after the first is acknowledged (at most 500 ms later): a reader
  // without a reliable session yet drops the first.
  Status publishAccepted(const std::string& correlation_id);
  Status publishProgress(const PlanProgressMsg& progress);  // kPlanProgressTopic
  Status publishResult(const PlanResultMsg& result);        // kPlanResultTopic

  // Replaces the handler of requests arriving on kPlanRequestTopic (empty = drop them). It runs on
  // the DDS listener thread: hand long work (planning) to another thread. Exceptions it throws are
  // caught and logged. Requests arriving while no handler is set are dropped.
  void onPlanRequest(PlanRequestHandler handler);

  // Waits until every matched reader acknowledged everything written so far on the result, scene,
  // plan and path topics (call before exiting so the last result is not lost; progress is not waited
  // for). False on timeout.
  bool waitForAcknowledgments(const Deadline& deadline);

  // Waits until at least `count` readers of kPlanResultTopic are matched (false on timeout). A
  // requester's result reader is discovered independently of its request writer: wait (bounded)
  // before answering a request so that a VOLATILE result is not written before it matched.
  bool waitForResultSubscribers(int count, const Deadline& deadline) const;
  // Waits until a reader of the result topic in the participant that sent `request` has been
  // matched for 250 ms — its reliable session has started with our first heartbeat; a Cyclone DDS
  // reader drops data that arrives before it — (false on timeout). Another node's reader matched long ago (or
  // one of an exited node not yet unmatched) does not count. A request without a known requester waits for
  // any one reader.
  bool waitForRequester(const PlanRequestMsg& request, const Deadline& deadline) const;

  // Matched remote endpoints: readers of the result topic, writers of the request topic.
  int resultSubscribers() const;
  int requestPublishers() const;
  // Path topics written so far ("rt/asymov/f1/path", ...), sorted.
  std::vector<std::string> pathTopics() const;
  const Ros2Options& options() const { return options_; }
  const Ros2Topics& topics() const { return topics_; }

  const std::shared_ptr<transport::Participant>& participant() const { return participant_; }

  // Lists more endpoints of this process's node on ros_discovery_info (a service's or action's
  // readers and writers on the same participant), and announces the node again.
  Status addNodeEndpoints(const std::vector<eprosima::fastrtps::rtps::GUID_t>& readers,
                          const std::vector<eprosima::fastrtps::rtps::GUID_t>& writers);

 private:
  Ros2Bridge(std::shared_ptr<transport::Participant> participant, Ros2Options options);
  // Announces the bridge's node and its endpoints on ros_discovery_info. Caller holds endpoints_->mutex.
  Status publishGraph();
  // The writer of robotPathTopic(robot), created on first use. Caller holds endpoints_->mutex.
  StatusOr<eprosima::fastdds::dds::DataWriter*> pathWriter(const std::string& robot);

  std::shared_ptr<transport::Participant> participant_;
  Ros2Options options_;
  Ros2Topics topics_;
  std::unique_ptr<internal::BridgeEndpoints> endpoints_;
};

}  // namespace asymov::ros2
