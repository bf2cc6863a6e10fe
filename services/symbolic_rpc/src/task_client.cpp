// TaskServiceClient: typed task-service calls over transport::RpcClient (idl/task.idl payloads).
#include "asymov/symbolic_rpc/task_client.h"

#include <fstream>
#include <sstream>
#include <utility>

#include "asymov/idl/task.h"

namespace asymov::symbolic_rpc {

namespace {

// A deferred future that decodes the reply with `decode` when asked for.
template <typename R, typename Decode>
std::future<R> then(std::future<transport::RpcReply> reply, Decode decode) {
  return std::async(std::launch::deferred,
                    [reply = std::move(reply), decode = std::move(decode)]() mutable -> R {
                      transport::RpcReply r = reply.get();
                      if (!r.status.isOk()) return R(r.status);
                      return decode(r.payload);
                    });
}

template <typename R>
std::future<R> ready(R value) {
  std::promise<R> promise;
  promise.set_value(std::move(value));
  return promise.get_future();
}

task::StateRequest stateRequest(const std::string& problem_id, const symbolic::State& state) {
  task::StateRequest request;
  request.protocol_version(transport::protocolVersion());
  request.problem_id(problem_id);
  request.state(state.words());
  request.action(-1);
  return request;
}

StatusOr<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return notFound("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string baseName(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

StatusOr<std::unique_ptr<TaskServiceClient>> TaskServiceClient::create(
    std::shared_ptr<transport::Participant> participant, const std::string& worker_id,
    transport::RpcClientOptions options) {
  options.server_id = worker_id;
  auto rpc = transport::RpcClient::create(std::move(participant), std::move(options));
  if (!rpc.isOk()) return rpc.status();
  return std::unique_ptr<TaskServiceClient>(new TaskServiceClient(std::move(*rpc)));
}

TaskServiceClient::TaskServiceClient(std::unique_ptr<transport::RpcClient> rpc) : rpc_(std::move(rpc)) {}

Status TaskServiceClient::waitForWorker(const Deadline& deadline) { return rpc_->waitForServer(deadline); }
bool TaskServiceClient::workerAvailable() const { return rpc_->serverAvailable(); }
void TaskServiceClient::flush() { rpc_->flush(); }

std::future<StatusOr<ProblemInfo>> TaskServiceClient::load(
    const std::string& problem_id, const std::string& domain_name, const std::string& domain_text,
    const std::string& problem_name, const std::string& problem_text, Deadline deadline) {
  task::LoadRequest request;
  request.protocol_version(transport::protocolVersion());
  request.problem_id(problem_id);
  request.domain_name(domain_name);
  request.domain_text(domain_text);
  request.problem_name(problem_name);
  request.problem_text(problem_text);
  auto reply = rpc_->call(kMethodLoad, encodeMessage(request), std::move(deadline));
  return then<StatusOr<ProblemInfo>>(
      std::move(reply), [](const transport::Bytes& payload) -> StatusOr<ProblemInfo> {
        auto decoded = decodeMessage<task::LoadReply>(payload, "load reply");
        if (!decoded.isOk()) return decoded.status();
        ProblemInfo info;
        info.problem_id = decoded->problem_id();
        info.num_facts = decoded->num_facts();
        info.num_actions = decoded->num_actions();
        info.num_static_facts = decoded->num_static_facts();
        info.words_per_state = decoded->words_per_state();
        info.uses_action_costs = decoded->uses_action_costs();
        // Words beyond the fact bits hold the numeric fluents' values.
        const std::size_t fact_words = (info.num_facts + 63) / 64;
        auto initial =
            stateFromWords(decoded->initial_state(), info.num_facts,
                           info.words_per_state > fact_words ? info.words_per_state - fact_words : 0);
        if (!initial.isOk()) return initial.status();
        info.initial_state = std::move(*initial);
        return info;
      });
}

std::future<StatusOr<ProblemInfo>> TaskServiceClient::loadFiles(const std::string& problem_id,
                                                                const std::string& domain_path,
                                                                const std::string& problem_path,
                                                                Deadline deadline) {
  auto domain = readFile(domain_path);
  if (!domain.isOk()) return ready(StatusOr<ProblemInfo>(domain.status()));
  auto problem = readFile(problem_path);
  if (!problem.isOk()) return ready(StatusOr<ProblemInfo>(problem.status()));
  return load(problem_id, baseName(domain_path), *domain, baseName(problem_path), *problem,
              std::move(deadline));
}

std::future<transport::RpcReply> TaskServiceClient::sendEvaluate(
    const std::string& problem_id, HeuristicKind kind, std::span<const symbolic::State> states,
    std::span<const double> cost_override, std::span<const symbolic::FactId> fact_costs_of,
    Deadline deadline) {
  task::EvaluateRequest request;
  request.protocol_version(transport::protocolVersion());
  request.problem_id(problem_id);
  request.heuristic(std::string(heuristicKindName(kind)));
  request.num_states(static_cast<std::uint32_t>(states.size()));
  std::vector<std::uint64_t> words;
  if (!states.empty()) words.reserve(states.size() * states.front().numWords());
  for (const auto& s : states) words.insert(words.end(), s.words().begin(), s.words().end());
  request.state_words(std::move(words));
  request.cost_override(std::vector<double>(cost_override.begin(), cost_override.end()));
  request.fact_costs_of(std::vector<std::int32_t>(fact_costs_of.begin(), fact_costs_of.end()));
  return rpc_->call(kMethodEvaluate, encodeMessage(request), std::move(deadline));
}

namespace {

StatusOr<std::vector<TaskServiceClient::Evaluation>> decodeEvaluations(const transport::Bytes& payload,
                                                                       std::size_t expected,
                                                                       std::size_t facts) {
  auto decoded = decodeMessage<task::EvaluateReply>(payload, "evaluate reply");
  if (!decoded.isOk()) return decoded.status();
  if (decoded->results().size() != expected) {
    return internalError("evaluate reply has " + std::to_string(decoded->results().size()) + " results for " +
                         std::to_string(expected) + " states");
  }
  std::vector<TaskServiceClient::Evaluation> results;
  results.reserve(expected);
  for (auto& e : decoded->results()) {
    if (e.fact_costs().size() != facts) {
      return internalError("evaluate reply has " + std::to_string(e.fact_costs().size()) +
                           " fact costs for " + std::to_string(facts) + " facts asked");
    }
    TaskServiceClient::Evaluation r;
    r.result.h = e.h();
    r.result.dead_end = e.dead_end();
    r.result.relaxed_plan.assign(e.relaxed_plan().begin(), e.relaxed_plan().end());
    r.result.helpful_actions.assign(e.helpful_actions().begin(), e.helpful_actions().end());
    r.fact_costs = std::move(e.fact_costs());
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace

std::future<StatusOr<std::vector<symbolic::HeuristicResult>>> TaskServiceClient::evaluate(
    const std::string& problem_id, HeuristicKind kind, std::span<const symbolic::State> states,
    std::span<const double> cost_override, Deadline deadline) {
  using Result = StatusOr<std::vector<symbolic::HeuristicResult>>;
  auto reply = sendEvaluate(problem_id, kind, states, cost_override, {}, std::move(deadline));
  return then<Result>(std::move(reply),
                      [expected = states.size()](const transport::Bytes& payload) -> Result {
                        auto evaluations = decodeEvaluations(payload, expected, 0);
                        if (!evaluations.isOk()) return evaluations.status();
                        std::vector<symbolic::HeuristicResult> results;
                        results.reserve(expected);
                        for (auto& e : *evaluations) results.push_back(std::move(e.result));
                        return results;
                      });
}

std::future<StatusOr<std::vector<TaskServiceClient::Evaluation>>> TaskServiceClient::evaluateWithFactCosts(
    const std::string& problem_id, HeuristicKind kind, std::span<const symbolic::State> states,
    std::span<const double> cost_override, std::span<const symbolic::FactId> fact_costs_of,
    Deadline deadline) {
  using Result = StatusOr<std::vector<Evaluation>>;
  auto reply = sendEvaluate(problem_id, kind, states, cost_override, fact_costs_of, std::move(deadline));
  return then<Result>(std::move(reply), [expected = states.size(),
                                         facts = fact_costs_of.size()](const transport::Bytes& payload) {
    return decodeEvaluations(payload, expected, facts);
  });
}

std::future<StatusOr<std::vector<symbolic::ActionId>>> TaskServiceClient::applicable(
    const std::string& problem_id, const symbolic::State& state, Deadline deadline) {
  using Result = StatusOr<std::vector<symbolic::ActionId>>;
  auto reply =
      rpc_->call(kMethodApplicable, encodeMessage(stateRequest(problem_id, state)), std::move(deadline));
  return then<Result>(std::move(reply), [](const transport::Bytes& payload) -> Result {
    auto decoded = decodeMessage<task::ApplicableReply>(payload, "applicable reply");
    if (!decoded.isOk()) return decoded.status();
    return std::vector<symbolic::ActionId>(decoded->actions().begin(), decoded->actions().end());
  });
}

std::future<StatusOr<symbolic::State>> TaskServiceClient::successor(const std::string& problem_id,
                                                                    const symbolic::State& state,
                                                                    symbolic::ActionId action,
                                                                    Deadline deadline) {
  using Result = StatusOr<symbolic::State>;
  auto request = stateRequest(problem_id, state);
  request.action(action);
  std::size_t num_words = state.numWords();
  auto reply = rpc_->call(kMethodSuccessor, encodeMessage(request), std::move(deadline));
  return then<Result>(std::move(reply), [num_words](const transport::Bytes& payload) -> Result {
    auto decoded = decodeMessage<task::SuccessorReply>(payload, "successor reply");
    if (!decoded.isOk()) return decoded.status();
    if (decoded->state().size() != num_words)
      return internalError("successor reply has a state of another size");
    symbolic::State next;
    next.words() = std::move(decoded->state());
    return next;
  });
}

std::future<StatusOr<bool>> TaskServiceClient::goal(const std::string& problem_id,
                                                    const symbolic::State& state, Deadline deadline) {
  using Result = StatusOr<bool>;
  auto reply = rpc_->call(kMethodGoal, encodeMessage(stateRequest(problem_id, state)), std::move(deadline));
  return then<Result>(std::move(reply), [](const transport::Bytes& payload) -> Result {
    auto decoded = decodeMessage<task::GoalReply>(payload, "goal reply");
    if (!decoded.isOk()) return decoded.status();
    return decoded->goal();
  });
}

std::future<Status> TaskServiceClient::unload(const std::string& problem_id, Deadline deadline) {
  task::UnloadRequest request;
  request.protocol_version(transport::protocolVersion());
  request.problem_id(problem_id);
  auto reply = rpc_->call(kMethodUnload, encodeMessage(request), std::move(deadline));
  return then<Status>(std::move(reply), [](const transport::Bytes& payload) -> Status {
    auto decoded = decodeMessage<task::UnloadReply>(payload, "unload reply");
    return decoded.isOk() ? Status::ok() : decoded.status();
  });
}

}  // namespace asymov::symbolic_rpc
