// ValidatePlanService: asymov_msgs/srv/ValidatePlan with rmw_fastrtps's request/reply conventions.
#include "asymov/ros2/validate_plan_service.h"

#include <asymov_msgs/srv/ValidatePlan_RequestPubSubTypes.h>
#include <asymov_msgs/srv/ValidatePlan_ResponsePubSubTypes.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "asymov/core/diagnostics.h"
#include "asymov/core/exit_codes.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"
#include "internal/ros_service.h"

namespace asymov::ros2 {

namespace rtps = eprosima::fastrtps::rtps;

std::string serviceRequestTopic(std::string_view ros_namespace, std::string_view name) {
  return "rq/" + std::string(ros_namespace) + "/" + std::string(name) + "Request";
}
std::string serviceReplyTopic(std::string_view ros_namespace, std::string_view name) {
  return "rr/" + std::string(ros_namespace) + "/" + std::string(name) + "Reply";
}

namespace internal {

using ValidateService = RosService<asymov_msgs::srv::ValidatePlan_RequestPubSubType,
                                   asymov_msgs::srv::ValidatePlan_ResponsePubSubType>;

struct PendingRequest {
  asymov_msgs::srv::ValidatePlan_Request request;
  rtps::SampleIdentity reply_to;  // the related sample identity of the reply
};

struct ValidateEndpoints {
  std::unique_ptr<ValidateService> service;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<PendingRequest> queue;
  bool stopping = false;
  std::atomic<std::size_t> answered{0};
  std::thread thread;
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
  auto service = internal::ValidateService::create(
      participant, checked->ros_namespace + "/" + kValidatePlanService,
      [&e](asymov_msgs::srv::ValidatePlan_Request&& request, const rtps::SampleIdentity& reply_to) {
        {
          std::lock_guard lock(e.mutex);
          e.queue.push_back({std::move(request), reply_to});
        }
        e.changed.notify_all();
      });
  if (!service.isOk()) return service.status();
  e.service = std::move(*service);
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
    if (!e.service->reply(pending.reply_to, response)) spdlog::warn("ros2: validate_plan reply not written");
    ++e.answered;
  }
}

std::size_t ValidatePlanService::answered() const { return endpoints_->answered.load(); }

std::vector<rtps::GUID_t> ValidatePlanService::readers() const {
  return {endpoints_->service->reader()->guid()};
}
std::vector<rtps::GUID_t> ValidatePlanService::writers() const {
  return {endpoints_->service->writer()->guid()};
}

ValidatePlanService::~ValidatePlanService() {
  auto& e = *endpoints_;
  if (e.service) e.service->reader()->set_listener(nullptr);
  {
    std::lock_guard lock(e.mutex);
    e.stopping = true;
  }
  e.changed.notify_all();
  if (e.thread.joinable()) e.thread.join();
  e.service.reset();
}

}  // namespace asymov::ros2
