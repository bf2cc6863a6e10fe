// ValidatePlanService: asymov_msgs/srv/ValidatePlan with rmw_fastrtps's request/reply conventions.
#include "asymov/ros2/validate_plan_service.h"

#include <asymov_msgs/srv/ValidatePlan_RequestPubSubTypes.h>
#include <asymov_msgs/srv/ValidatePlan_ResponsePubSubTypes.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "asymov/core/diagnostics.h"
#include "asymov/core/exit_codes.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"
#include "internal/ros2_qos.h"

namespace asymov::ros2 {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::string serviceRequestTopic(std::string_view ros_namespace, std::string_view name) {
  return "rq/" + std::string(ros_namespace) + "/" + std::string(name) + "Request";
}
std::string serviceReplyTopic(std::string_view ros_namespace, std::string_view name) {
  return "rr/" + std::string(ros_namespace) + "/" + std::string(name) + "Reply";
}

namespace internal {

struct PendingRequest {
  asymov_msgs::srv::ValidatePlan_Request request;
  rtps::SampleIdentity reply_to;  // the related sample identity of the reply
};

struct ValidateEndpoints : fdds::DataReaderListener {
  fdds::DataReader* reader = nullptr;
  fdds::DataWriter* writer = nullptr;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<PendingRequest> queue;
  bool stopping = false;
  std::atomic<std::size_t> answered{0};
  std::thread thread;

  void on_data_available(fdds::DataReader* r) override {
    asymov_msgs::srv::ValidatePlan_Request sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      PendingRequest pending{std::move(sample), info.sample_identity};
      // rmw_fastrtps clients put their reply reader's GUID in the request's related sample identity.
      if (info.related_sample_identity.writer_guid() != rtps::GUID_t::unknown())
        pending.reply_to.writer_guid() = info.related_sample_identity.writer_guid();
      {
        std::lock_guard lock(mutex);
        queue.push_back(std::move(pending));
      }
      changed.notify_all();
      sample = asymov_msgs::srv::ValidatePlan_Request();
    }
  }
};

}  // namespace internal

namespace {

// The validator's answer to one request (exit codes as `asymov validate`).
asymov_msgs::srv::ValidatePlan_Response validate(const asymov_msgs::srv::ValidatePlan_Request& request) {
  asymov_msgs::srv::ValidatePlan_Response response;
  Diagnostics diagnostics;
  const auto doc = nlohmann::json::parse(request.plan_json(), nullptr, false);
  auto plan = doc.is_discarded() ? StatusOr<plan::PlanFile>(invalidArgument("plan_json: not JSON"))
                                 : plan::planFromJson(doc, "plan_json", diagnostics);
  if (!plan.isOk()) {
    response.valid(false);
    response.exit_code(kExitInputError);
    response.report(plan.status().message() + (diagnostics.empty() ? "" : "\n" + diagnostics.toString()));
    return response;
  }
  plan::ValidationOptions options;
  options.self_contained = true;
  std::filesystem::path dir;
  if (!request.domain_pddl().empty() && !request.problem_pddl().empty()) {
    // The symbolic checks read files: the texts go to a folder of this request.
    static std::atomic<int> counter{0};
    dir = std::filesystem::temp_directory_path() /
          ("asymov-validate-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "domain.pddl") << request.domain_pddl();
    std::ofstream(dir / "problem.pddl") << request.problem_pddl();
    options.domain_file = (dir / "domain.pddl").string();
    options.problem_file = (dir / "problem.pddl").string();
  } else {
    options.check_symbolic = false;
  }
  const auto report = plan::validatePlan(*plan, options);
  if (!dir.empty()) std::filesystem::remove_all(dir);
  response.valid(report.valid);
  response.exit_code(report.valid ? kExitSolved : kExitPlanInvalid);
  response.report(report.toString());
  return response;
}

}  // namespace

ValidatePlanService::ValidatePlanService(std::shared_ptr<transport::Participant> participant)
    : participant_(std::move(participant)), endpoints_(std::make_unique<internal::ValidateEndpoints>()) {}

StatusOr<std::unique_ptr<ValidatePlanService>> ValidatePlanService::create(
    std::shared_ptr<transport::Participant> participant, const Ros2Options& ros2) {
  if (participant == nullptr || participant->get() == nullptr)
    return invalidArgument("ros2: ValidatePlanService::create needs a participant");
  auto checked = checkRos2Options(ros2);
  if (!checked.isOk()) return checked.status();
  std::unique_ptr<ValidatePlanService> self(new ValidatePlanService(participant));
  auto& e = *self->endpoints_;
  const std::string rq = serviceRequestTopic(checked->ros_namespace, kValidatePlanService);
  const std::string rr = serviceReplyTopic(checked->ros_namespace, kValidatePlanService);
  auto reply_topic = participant->topic<asymov_msgs::srv::ValidatePlan_ResponsePubSubType>(rr);
  if (!reply_topic.isOk()) return reply_topic.status();
  e.writer = participant->publisher()->create_datawriter(
      *reply_topic, internal::rosWriterQos(internal::Latching::kVolatile));
  if (e.writer == nullptr) return participant->endpointRefused(true, rr, "ros2: ");
  auto request_topic = participant->topic<asymov_msgs::srv::ValidatePlan_RequestPubSubType>(rq);
  if (!request_topic.isOk()) return request_topic.status();
  e.reader = participant->subscriber()->create_datareader(
      *request_topic, internal::rosReaderQos(internal::Latching::kVolatile), &e,
      fdds::StatusMask::data_available());
  if (e.reader == nullptr) return participant->endpointRefused(false, rq, "ros2: ");
  e.thread = std::thread([raw = self.get()] { raw->run(); });
  return self;
}

void ValidatePlanService::run() {
  auto& e = *endpoints_;
  while (true) {
    internal::PendingRequest pending;
    {
      std::unique_lock lock(e.mutex);
      e.changed.wait(lock, [&] { return e.stopping || !e.queue.empty(); });
      if (e.stopping) return;
      pending = std::move(e.queue.front());
      e.queue.pop_front();
    }
    auto response = validate(pending.request);
    rtps::WriteParams params;
    params.related_sample_identity(pending.reply_to);
    if (!e.writer->write(&response, params)) spdlog::warn("ros2: validate_plan reply not written");
    ++e.answered;
  }
}

std::size_t ValidatePlanService::answered() const { return endpoints_->answered.load(); }

ValidatePlanService::~ValidatePlanService() {
  auto& e = *endpoints_;
  if (e.reader != nullptr) e.reader->set_listener(nullptr);
  {
    std::lock_guard lock(e.mutex);
    e.stopping = true;
  }
  e.changed.notify_all();
  if (e.thread.joinable()) e.thread.join();
  if (e.reader != nullptr) participant_->subscriber()->delete_datareader(e.reader);
  if (e.writer != nullptr) participant_->publisher()->delete_datawriter(e.writer);
}

}  // namespace asymov::ros2
