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
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace asymov::symbolic
