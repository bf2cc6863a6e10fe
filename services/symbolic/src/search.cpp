// search(): dispatch to the engines, timing and the EHC -> GBFS fallback.
#include "asymov/symbolic/search.h"

#include "search_internal.h"

namespace asymov::symbolic {

StatusOr<SearchOptions::Algorithm> parseAlgorithm(std::string_view name) {
  if (name == "ehc") return SearchOptions::Algorithm::kEhc;
  if (name == "gbfs") return SearchOptions::Algorithm::kGbfs;
  if (name == "wastar") return SearchOptions::Algorithm::kWAstar;
  if (name == "lama") return SearchOptions::Algorithm::kLama;
  return invalidArgument("unknown search '" + std::string(name) + "' (expected ehc, gbfs, wastar or lama)");
}

namespace {

// LAMA's restarting weighted A*: lazy (deferred evaluation, h_FF with preferred operators and
// boosting), w = 5, 3, 2, 1 over the incumbent's cost bound. A run that
// exhausts its (pruned) space moves to the next weight; w = 1 exhausting it ends the phase (no
// better plan within what h_FF lets weighted A* see; while it finds better ones it runs again); the
// time budget or deadline ends the phase too.
void improve(const std::shared_ptr<const GroundTask>& task, const SearchOptions& options,
             const Deadline& deadline, SearchResult& result) {
  const Deadline budget = deadline.within(std::chrono::duration<double>(options.improve_seconds));
  result.improvements.push_back(result.cost);
  const double weights[] = {5.0, 3.0, 2.0, 1.0};
  for (std::size_t i = 0; i < 4; ++i) {
    const double w = weights[i];
    if (budget.expired()) return;
    SearchOptions o = options;  // the weight goes to the engine itself
    o.cost_bound = result.cost;
    SearchResult r;
    internal::SearchContext ctx{task, o, budget, r};
    ++result.improve_iterations;
    internal::runGreedyBestFirst(ctx, w);
    result.expansions += r.expansions;
    result.evaluations += r.evaluations;
    result.generated += r.generated;
    result.states_stored = std::max(result.states_stored, r.states_stored);
    if (r.status.code() == StatusCode::kResourceExhausted) return;  // keep the incumbent
    if (!r.status.isOk()) continue;  // exhausted under the bound, or the budget ran out
    const double cost = task->planCost(r.plan);
    if (cost < result.cost) {
      result.plan = std::move(r.plan);
      result.cost = cost;
      result.improvements.push_back(cost);
      if (w == 1.0) --i;  // w = 1 runs again under the new bound until it finds nothing better
    }
  }
  result.improve_complete = !budget.expired();
}

}  // namespace

SearchResult search(std::shared_ptr<const GroundTask> task, const SearchOptions& options,
                    const Deadline& deadline) {
  auto start = Clock::now();
  SearchResult result;
  result.status = notFound("no plan: the task is unsolvable");
  if (!options.cost_override.empty() && options.cost_override.size() != task->numActions()) {
    result.status = invalidArgument("cost_override must have one entry per action");
    return result;
  }
  internal::SearchContext ctx{task, options, deadline, result};
  if (options.algorithm == SearchOptions::Algorithm::kEhc) {
    auto outcome = internal::runEnforcedHillClimbing(ctx);
    if (outcome == internal::EhcOutcome::kFailed) {
      result.status = notFound("no plan: the task is unsolvable");
      if (options.ehc_fallback) {
        result.used_fallback = true;
        result.plan.clear();
        internal::runGreedyBestFirst(ctx);
      } else {
        result.status = notFound("enforced hill-climbing failed (fallback disabled)");
      }
    }
  } else if (options.algorithm == SearchOptions::Algorithm::kGbfs) {
    internal::runGreedyBestFirst(ctx);
  } else if (options.algorithm == SearchOptions::Algorithm::kLama) {
    internal::runLandmarkGreedy(ctx);
  } else {
    internal::runWeightedAStar(ctx);
  }
  if (result.status.isOk()) result.cost = task->planCost(result.plan);
  if (result.status.isOk() && options.improve_seconds > 0) improve(task, options, deadline, result);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace asymov::symbolic
