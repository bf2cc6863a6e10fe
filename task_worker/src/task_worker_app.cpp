// TaskWorkerApp: problem registry and the task service's RPC handlers (see task_worker_app.h).
#include "task_worker_app.h"

#include <utility>

#include "asymov/idl/task.h"

namespace asymov::task_worker {

namespace {

using symbolic_rpc::decodeMessage;
using symbolic_rpc::encodeMessage;
using symbolic_rpc::HeuristicKind;
using transport::Bytes;
using transport::RequestContext;

// Largest batch one evaluate call may carry (keeps a bad num_states from allocating gigabytes).
constexpr std::size_t kMaxBatchStates = 1'000'000;

std::unique_ptr<symbolic::RelaxedHeuristic> makeHeuristic(std::shared_ptr<const symbolic::GroundTask> task,
                                                          HeuristicKind kind) {
  switch (kind) {
    case HeuristicKind::kAdd:
      return std::make_unique<symbolic::HAddHeuristic>(std::move(task));
    case HeuristicKind::kMax:
      return std::make_unique<symbolic::HMaxHeuristic>(std::move(task));
    case HeuristicKind::kFF:
      break;
  }
  return std::make_unique<symbolic::FFHeuristic>(std::move(task));
}

Status expiredStatus(const RequestContext& context, const std::string& what) {
  if (context.deadline.cancelled()) return cancelled(what + " cancelled by the caller");
  return deadlineExceeded(what + " passed its deadline");
}

}  // namespace

std::unique_ptr<symbolic::RelaxedHeuristic> LoadedProblem::acquire(HeuristicKind kind) {
  {
    std::lock_guard lock(mutex_);
    auto& free = pool_[kind];
    if (!free.empty()) {
      auto h = std::move(free.back());
      free.pop_back();
      return h;
    }
  }
  return makeHeuristic(task_, kind);
}

void LoadedProblem::release(HeuristicKind kind, std::unique_ptr<symbolic::RelaxedHeuristic> heuristic) {
  std::lock_guard lock(mutex_);
  pool_[kind].push_back(std::move(heuristic));
}

StatusOr<std::unique_ptr<TaskWorkerApp>> TaskWorkerApp::create(
    std::shared_ptr<transport::Participant> participant, TaskWorkerOptions options) {
  if (options.worker_id.empty()) return invalidArgument("--id must not be empty");
  if (options.threads == 0) return invalidArgument("--threads must be at least 1");
  std::unique_ptr<TaskWorkerApp> app(new TaskWorkerApp(options));
  transport::RpcServerOptions server_options;
  server_options.server_id = options.worker_id;
  server_options.worker_threads = options.threads;
  server_options.role = symbolic_rpc::kTaskRole;
  auto server = transport::RpcServer::create(std::move(participant), server_options);
  if (!server.isOk()) return server.status();
  TaskWorkerApp* self = app.get();
  auto bind = [self](auto method) {
    return [self, method](const RequestContext& c, const Bytes& p) { return (self->*method)(c, p); };
  };
  (*server)->registerHandler(symbolic_rpc::kMethodLoad, bind(&TaskWorkerApp::handleLoad));
  (*server)->registerHandler(symbolic_rpc::kMethodEvaluate, bind(&TaskWorkerApp::handleEvaluate));
  (*server)->registerHandler(symbolic_rpc::kMethodApplicable, bind(&TaskWorkerApp::handleApplicable));
  (*server)->registerHandler(symbolic_rpc::kMethodSuccessor, bind(&TaskWorkerApp::handleSuccessor));
  (*server)->registerHandler(symbolic_rpc::kMethodGoal, bind(&TaskWorkerApp::handleGoal));
  (*server)->registerHandler(symbolic_rpc::kMethodUnload, bind(&TaskWorkerApp::handleUnload));
  app->server_ = std::move(*server);
  return app;
}

TaskWorkerApp::~TaskWorkerApp() { server_.reset(); }

std::size_t TaskWorkerApp::problemCount() const {
  std::shared_lock lock(mutex_);
  return problems_.size();
}

StatusOr<std::shared_ptr<LoadedProblem>> TaskWorkerApp::find(const std::string& problem_id) const {
  std::shared_lock lock(mutex_);
  auto it = problems_.find(problem_id);
  if (it == problems_.end())
    return notFound("problem '" + problem_id + "' is not loaded on " + options_.worker_id);
  return it->second;
}

StatusOr<Bytes> TaskWorkerApp::handleLoad(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<task::LoadRequest>(payload, "load request");
  if (!request.isOk()) return request.status();
  if (request->problem_id().empty()) return invalidArgument("load: empty problem id");
  std::string domain_name = request->domain_name().empty() ? "domain.pddl" : request->domain_name();
  std::string problem_name = request->problem_name().empty() ? "problem.pddl" : request->problem_name();
  Diagnostics diagnostics;
  auto loaded = symbolic::loadTaskFromText(request->domain_text(), domain_name, request->problem_text(),
                                           problem_name, diagnostics, context.deadline);
  if (!loaded.isOk()) {
    std::string message = diagnostics.empty() ? loaded.status().message() : diagnostics.toString();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return Status(loaded.status().code(), message, options_.worker_id);
  }
  std::shared_ptr<const symbolic::GroundTask> ground = *loaded;
  task::LoadReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.problem_id(request->problem_id());
  reply.num_facts(static_cast<std::uint32_t>(ground->numFacts()));
  reply.num_actions(static_cast<std::uint32_t>(ground->numActions()));
  reply.num_static_facts(static_cast<std::uint32_t>(ground->staticFacts().size()));
  reply.words_per_state(static_cast<std::uint32_t>(ground->initialState().numWords()));
  reply.uses_action_costs(ground->usesActionCosts());
  reply.initial_state(ground->initialState().words());
  {
    std::unique_lock lock(mutex_);
    problems_[request->problem_id()] = std::make_shared<LoadedProblem>(std::move(ground));
  }
  return encodeMessage(reply);
}

StatusOr<Bytes> TaskWorkerApp::handleEvaluate(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<task::EvaluateRequest>(payload, "evaluate request");
  if (!request.isOk()) return request.status();
  auto kind = symbolic_rpc::parseHeuristicKind(request->heuristic());
  if (!kind.isOk()) return kind.status();
  auto problem = find(request->problem_id());
  if (!problem.isOk()) return problem.status();
  const symbolic::GroundTask& ground = (*problem)->task();
  const std::size_t num_states = request->num_states();
  if (num_states > kMaxBatchStates) {
    return invalidArgument("evaluate: batch of " + std::to_string(num_states) + " states, at most " +
                           std::to_string(kMaxBatchStates) + " per call");
  }
  const std::size_t words_per_state = ground.initialState().numWords();
  if (request->state_words().size() != num_states * words_per_state) {
    return invalidArgument("evaluate: " + std::to_string(request->state_words().size()) +
                           " state words for " + std::to_string(num_states) + " states of " +
                           std::to_string(words_per_state) + " words");
  }
  const auto& costs = request->cost_override();
  if (!costs.empty() && costs.size() != ground.numActions()) {
    return invalidArgument("evaluate: cost override has " + std::to_string(costs.size()) +
                           " entries, the problem has " + std::to_string(ground.numActions()) + " actions");
  }
  for (double c : costs) {
    if (!(c >= 0)) return invalidArgument("evaluate: cost override entries must be >= 0 (or +inf)");
  }
  for (std::int32_t f : request->fact_costs_of()) {
    if (f < 0 || static_cast<std::size_t>(f) >= ground.numFacts()) {
      return invalidArgument("evaluate: fact " + std::to_string(f) + " out of range [0, " +
                             std::to_string(ground.numFacts()) + ")");
    }
  }
  std::vector<symbolic::State> states;
  states.reserve(num_states);
  std::span<const std::uint64_t> words(request->state_words());
  for (std::size_t i = 0; i < num_states; ++i) {
    auto s = symbolic_rpc::stateFromWords(words.subspan(i * words_per_state, words_per_state),
                                          ground.numFacts(), ground.numNumericVars());
    if (!s.isOk())
      return invalidArgument("evaluate: state " + std::to_string(i) + ": " + s.status().message());
    states.push_back(std::move(*s));
  }
  task::EvaluateReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.results().reserve(num_states);
  auto heuristic = (*problem)->acquire(*kind);
  for (const auto& s : states) {
    if (context.deadline.expired()) {
      (*problem)->release(*kind, std::move(heuristic));
      return expiredStatus(context, "evaluate");
    }
    symbolic::HeuristicResult r = heuristic->evaluate(s, costs);
    task::Evaluation e;
    e.h(r.h);
    e.dead_end(r.dead_end);
    e.relaxed_plan(std::vector<std::int32_t>(r.relaxed_plan.begin(), r.relaxed_plan.end()));
    e.helpful_actions(std::vector<std::int32_t>(r.helpful_actions.begin(), r.helpful_actions.end()));
    // Relaxed costs from the exploration of this state (the hybrid search prices blocking-fact subgoals).
    for (std::int32_t f : request->fact_costs_of()) e.fact_costs().push_back(heuristic->factCost(f));
    reply.results().push_back(std::move(e));
  }
  (*problem)->release(*kind, std::move(heuristic));
  return encodeMessage(reply);
}

namespace {

// The problem and state of a StateRequest, validated.
struct StateQuery {
  std::shared_ptr<LoadedProblem> problem;
  symbolic::State state;
  symbolic::ActionId action = -1;
};

}  // namespace

static StatusOr<StateQuery> stateQuery(
    const Bytes& payload, const char* what,
    const std::function<StatusOr<std::shared_ptr<LoadedProblem>>(const std::string&)>& find) {
  auto request = decodeMessage<task::StateRequest>(payload, std::string(what) + " request");
  if (!request.isOk()) return request.status();
  auto problem = find(request->problem_id());
  if (!problem.isOk()) return problem.status();
  auto state = symbolic_rpc::stateFromWords(request->state(), (*problem)->task().numFacts(),
                                            (*problem)->task().numNumericVars());
  if (!state.isOk()) return invalidArgument(std::string(what) + ": " + state.status().message());
  return StateQuery{std::move(*problem), std::move(*state), request->action()};
}

StatusOr<Bytes> TaskWorkerApp::handleApplicable(const RequestContext&, const Bytes& payload) {
  auto query = stateQuery(payload, "applicable", [this](const std::string& id) { return find(id); });
  if (!query.isOk()) return query.status();
  std::vector<symbolic::ActionId> actions;
  query->problem->task().applicable(query->state, actions);
  task::ApplicableReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.actions(std::vector<std::int32_t>(actions.begin(), actions.end()));
  return encodeMessage(reply);
}

StatusOr<Bytes> TaskWorkerApp::handleSuccessor(const RequestContext&, const Bytes& payload) {
  auto query = stateQuery(payload, "successor", [this](const std::string& id) { return find(id); });
  if (!query.isOk()) return query.status();
  const symbolic::GroundTask& ground = query->problem->task();
  if (query->action < 0 || static_cast<std::size_t>(query->action) >= ground.numActions()) {
    return invalidArgument("successor: action " + std::to_string(query->action) +
                           " out of range (problem has " + std::to_string(ground.numActions()) + " actions)");
  }
  if (!ground.isApplicable(query->state, query->action)) {
    return failedPrecondition("successor: action " + std::to_string(query->action) + " " +
                              ground.actions()[static_cast<std::size_t>(query->action)].toString() +
                              " is not applicable in the state");
  }
  task::SuccessorReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.state(ground.successor(query->state, query->action).words());
  return encodeMessage(reply);
}

StatusOr<Bytes> TaskWorkerApp::handleGoal(const RequestContext&, const Bytes& payload) {
  auto query = stateQuery(payload, "goal", [this](const std::string& id) { return find(id); });
  if (!query.isOk()) return query.status();
  task::GoalReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.goal(query->problem->task().isGoal(query->state));
  return encodeMessage(reply);
}

StatusOr<Bytes> TaskWorkerApp::handleUnload(const RequestContext&, const Bytes& payload) {
  auto request = decodeMessage<task::UnloadRequest>(payload, "unload request");
  if (!request.isOk()) return request.status();
  task::UnloadReply reply;
  reply.protocol_version(transport::protocolVersion());
  {
    std::unique_lock lock(mutex_);
    if (problems_.erase(request->problem_id()) == 0) {
      return notFound("problem '" + request->problem_id() + "' is not loaded on " + options_.worker_id);
    }
    reply.problems_left(static_cast<std::uint32_t>(problems_.size()));
  }
  return encodeMessage(reply);
}

}  // namespace asymov::task_worker
