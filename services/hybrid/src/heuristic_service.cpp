// The in-process heuristic service: h_FF from the symbolic library.
#include "asymov/hybrid/heuristic_service.h"

#include <algorithm>
#include <deque>

#include "asymov/core/worker_threads.h"

namespace asymov::hybrid {

namespace {

class LocalHeuristic final : public HeuristicService {
 public:
  LocalHeuristic(const symbolic::GroundTask& task, std::size_t threads) : threads_(threads) {
    const std::shared_ptr<const symbolic::GroundTask> shared(&task, [](const symbolic::GroundTask*) {});
    for (std::size_t t = 0; t < threads_.size(); ++t)
      heuristics_.emplace_back(shared, symbolic::RelaxedHeuristic::Kind::kFF);
  }

  double evaluate(const symbolic::State& s, std::span<const double> costs,
                  std::span<const symbolic::FactId> facts, std::vector<double>& fact_costs,
                  std::vector<symbolic::ActionId>* helpful) override {
    return evaluateOn(heuristics_.front(), s, costs, facts, fact_costs, helpful);
  }

  // The states split over the threads, one RelaxedHeuristic each: every value depends only on its
  // state and the costs, so the results are the same for any number of threads.
  void evaluateBatch(std::span<const symbolic::State> states, std::span<const double> costs,
                     std::span<const symbolic::FactId> facts, std::vector<double>& h,
                     std::vector<std::vector<double>>& fact_costs) override {
    h.resize(states.size());
    fact_costs.resize(states.size());
    threads_.run(states.size(), [&](std::size_t i, std::size_t thread) {
      h[i] = evaluateOn(heuristics_[thread], states[i], costs, facts, fact_costs[i], nullptr);
    });
  }

  std::string describe() const override {
    return threads_.size() > 1 ? "in process (" + std::to_string(threads_.size()) + " threads)"
                               : "in process";
  }

 private:
  static double evaluateOn(symbolic::RelaxedHeuristic& heuristic, const symbolic::State& s,
                           std::span<const double> costs, std::span<const symbolic::FactId> facts,
                           std::vector<double>& fact_costs, std::vector<symbolic::ActionId>* helpful) {
    double h;
    if (helpful != nullptr) {
      symbolic::HeuristicResult r = heuristic.evaluate(s, costs);
      h = r.h;
      *helpful = std::move(r.helpful_actions);
    } else {
      h = heuristic.value(s, costs);
    }
    fact_costs.clear();
    for (auto f : facts)
      fact_costs.push_back(h == symbolic::kInfinity ? symbolic::kInfinity : heuristic.factCost(f));
    return h;
  }

  WorkerThreads threads_;
  std::deque<symbolic::RelaxedHeuristic> heuristics_;  // one per thread
};

}  // namespace

void HeuristicService::evaluateBatch(std::span<const symbolic::State> states, std::span<const double> costs,
                                     std::span<const symbolic::FactId> facts, std::vector<double>& h,
                                     std::vector<std::vector<double>>& fact_costs) {
  h.resize(states.size());
  fact_costs.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) h[i] = evaluate(states[i], costs, facts, fact_costs[i]);
}

std::unique_ptr<HeuristicService> makeLocalHeuristic(const symbolic::GroundTask& task, std::size_t threads) {
  return std::make_unique<LocalHeuristic>(task, std::max<std::size_t>(1, threads));
}

}  // namespace asymov::hybrid
