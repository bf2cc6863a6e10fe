// Ros2Frontend: ROS 2 requests queued to a planning thread, results and progress back to ROS 2, the
// scene and the plan of every request published.
#include "ros2_frontend.h"

#include <spdlog/spdlog.h>

#include "asymov/core/diagnostics.h"
#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/plan/plan_json.h"

namespace asymov::coordinator {

plan_service::PlanRequest fromRos2(const ros2::PlanRequestMsg& msg) {
  plan_service::PlanRequest r;
  r.protocol_version(transport::protocolVersion());
  r.request_id(msg.correlation_id);
  auto file = [](const std::string& name, const std::string& text, const char* fallback) {
    plan_service::InputFile f;
    f.name(name.empty() ? fallback : name);
    f.text(text);
    return f;
  };
  r.scene(file(msg.scene_file_name, msg.scene_yaml, "scene.yaml"));
  r.domain(file(msg.domain_file_name, msg.domain_pddl, "domain.pddl"));
  r.problem(file(msg.problem_file_name, msg.problem_pddl, "problem.pddl"));
  r.seed(msg.seed == 0 ? 1 : msg.seed);
  r.time_limit(msg.time_limit > 0 ? msg.time_limit : 60.0);
  r.initial_nodes(150);
  r.back_propagation(true);
  r.learning(true);
  r.least_commitment(true);
  r.blocker_hint(true);
  r.distance_tiebreak(true);
  r.blocker_subgoals(true);
  r.helpful_actions(true);
  r.shared_roadmaps(true);
  r.improve(-1);
  r.portfolio(true);
  return r;
}

StatusOr<std::unique_ptr<Ros2Frontend>> Ros2Frontend::create(
    std::shared_ptr<transport::Participant> participant, CoordinatorService& service,
    const ros2::Ros2Options& ros2) {
  auto bridge = ros2::Ros2Bridge::create(participant, ros2);
  if (!bridge.isOk()) return bridge.status();
  std::unique_ptr<Ros2Frontend> self(new Ros2Frontend(std::move(*bridge), service));
  Ros2Frontend* raw = self.get();
  // At once: a node may send its request as soon as it discovers the request reader (queued until
  // the planning thread starts below).
  self->bridge_->onPlanRequest([raw](const ros2::PlanRequestMsg& msg) {
    std::lock_guard<std::mutex> lock(raw->mutex_);
    if (raw->stopping_) return;
    raw->queue_.push_back(msg);
    raw->changed_.notify_all();
  });
  auto validate = ros2::ValidatePlanService::create(participant, ros2);
  if (!validate.isOk()) return validate.status();
  self->validate_ = std::move(*validate);
  auto action = ros2::PlanActionServer::create(
      participant,
      [raw](const ros2::PlanRequestMsg& goal, const CancelToken& cancel,
            const std::function<void(const ros2::PlanProgressMsg&)>& feedback) {
        spdlog::info("ros2: plan action goal {}", goal.correlation_id);
        raw->publishScene(goal.scene_yaml, goal.scene_file_name);
        {
          std::lock_guard<std::mutex> lock(raw->scene_mutex_);
          raw->scene_published_for_ = goal.correlation_id;
        }
        return raw->planRequest(goal, cancel, feedback);
      },
      ros2);
  if (!action.isOk()) return action.status();
  self->action_ = std::move(*action);
  // One ROS 2 node, /<ns>/coordinator: the service's and the action's endpoints are its too.
  for (const auto& [readers, writers] : {std::pair{self->validate_->readers(), self->validate_->writers()},
                                         std::pair{self->action_->readers(), self->action_->writers()}}) {
    if (Status st = self->bridge_->addNodeEndpoints(readers, writers); !st.isOk())
      spdlog::warn("ros2: node endpoints not announced: {}", st.toString());
  }
  service.setObserver([raw](const plan_service::PlanRequest& request,
                            const plan_service::PlanResult& result) { raw->publish(request, result); });
  self->thread_ = std::thread([raw] { raw->run(); });
  return self;
}

Ros2Frontend::Ros2Frontend(std::unique_ptr<ros2::Ros2Bridge> bridge, CoordinatorService& service)
    : bridge_(std::move(bridge)), service_(service) {}

Ros2Frontend::~Ros2Frontend() {
  action_.reset();  // cancels its running goal
  bridge_->onPlanRequest({});
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
    cancel_.cancel();
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  service_.setObserver({});
  bridge_->waitForAcknowledgments(Deadline::in(std::chrono::seconds(2)));
}

void Ros2Frontend::publishScene(const std::string& yaml, const std::string& name) {
  Diagnostics diagnostics;
  auto scene = geometry::loadSceneFromString(yaml, name, diagnostics);
  if (!scene.isOk()) return;
  if (Status st = bridge_->publishScene(*scene); !st.isOk())
    spdlog::warn("ros2: scene not published: {}", st.toString());
}

void Ros2Frontend::publish(const plan_service::PlanRequest& request, const plan_service::PlanResult& result) {
  bool scene_done = false;
  {
    std::lock_guard<std::mutex> lock(scene_mutex_);
    scene_done = !scene_published_for_.empty() && scene_published_for_ == request.request_id();
    if (scene_done) scene_published_for_.clear();
  }
  if (!scene_done) publishScene(request.scene().text(), request.scene().name());
  if (result.plan_json().empty()) return;
  Diagnostics diagnostics;
  auto doc = nlohmann::json::parse(result.plan_json(), nullptr, false);
  auto plan = plan::planFromJson(doc, "plan", diagnostics);
  if (!plan.isOk()) return;
  if (Status st = bridge_->publishPlan(*plan); !st.isOk())
    spdlog::warn("ros2: plan not published: {}", st.toString());
}

void Ros2Frontend::run() {
  while (true) {
    ros2::PlanRequestMsg msg;
    CancelToken cancel;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      msg = std::move(queue_.front());
      queue_.pop_front();
      cancel = cancel_;
    }
    spdlog::info("ros2: plan request {}", msg.correlation_id);
    // The scene first, at once: its small samples bring the readers' reliable state in sync with
    // our writers before the (large) plan follows — Cyclone drops a large first sample otherwise.
    publishScene(msg.scene_yaml, msg.scene_file_name);
    {
      std::lock_guard<std::mutex> lock(scene_mutex_);
      scene_published_for_ = msg.correlation_id;
    }
    // The result topic is VOLATILE: give the requester's reader a moment to match first.
    if (!bridge_->waitForRequester(msg, Deadline::in(std::chrono::seconds(5), cancel))) {
      spdlog::warn("ros2: the requester's result reader is not matched yet; answering {} anyway",
                   msg.correlation_id);
    }
    if (Status st = bridge_->publishAccepted(msg.correlation_id); !st.isOk())
      spdlog::warn("ros2: accepted answer not published: {}", st.toString());
    const ros2::PlanResultMsg out = planRequest(
        msg, cancel, [this](const ros2::PlanProgressMsg& p) { (void)bridge_->publishProgress(p); });
    if (Status st = bridge_->publishResult(out); !st.isOk())
      spdlog::warn("ros2: result not published: {}", st.toString());
  }
}

ros2::PlanResultMsg Ros2Frontend::planRequest(
    const ros2::PlanRequestMsg& msg, const CancelToken& cancel,
    const std::function<void(const ros2::PlanProgressMsg&)>& progress) {
  const std::string id = msg.correlation_id;
  auto search_progress = [&progress, id](const hybrid::SearchStats& s, std::size_t frontier) {
    ros2::PlanProgressMsg p;
    p.correlation_id = id;
    p.seconds = s.seconds;
    p.expansions = s.expansions;
    p.roadmap_nodes = s.roadmap_nodes;
    p.text = "frontier " + std::to_string(frontier) + ", best h " + std::to_string(s.best_h);
    progress(p);
  };
  const auto result = service_.plan(fromRos2(msg), cancel, search_progress);
  ros2::PlanResultMsg out;
  out.correlation_id = id;
  if (!result.plan_json().empty()) {
    Diagnostics diagnostics;
    auto plan =
        plan::planFromJson(nlohmann::json::parse(result.plan_json(), nullptr, false), "plan", diagnostics);
    if (plan.isOk()) out = ros2::solvedResult(id, *plan);
  }
  out.exit_code = result.exit_code();
  out.status = result.exit_code() == kExitSolved ? "OK" : result.status_text();
  out.diagnostics = result.diagnostics();
  return out;
}

}  // namespace asymov::coordinator
