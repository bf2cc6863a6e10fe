// The in-process heuristic service: h_FF from the symbolic library.
#include "asymov/hybrid/heuristic_service.h"

namespace asymov::hybrid {

namespace {

class LocalHeuristic final : public HeuristicService {
 public:
  explicit LocalHeuristic(const symbolic::GroundTask& task)
      : heuristic_(std::shared_ptr<const symbolic::GroundTask>(&task, [](const symbolic::GroundTask*) {}),
                   symbolic::RelaxedHeuristic::Kind::kFF) {}

  double evaluate(const symbolic::State& s, std::span<const double> costs,
                  std::span<const symbolic::FactId> facts, std::vector<double>& fact_costs,
                  std::vector<symbolic::ActionId>* helpful) override {
    double h;
    if (helpful != nullptr) {
      symbolic::HeuristicResult r = heuristic_.evaluate(s, costs);
      h = r.h;
      *helpful = std::move(r.helpful_actions);
    } else {
      h = heuristic_.value(s, costs);
    }
    fact_costs.clear();
    for (auto f : facts)
      fact_costs.push_back(h == symbolic::kInfinity ? symbolic::kInfinity : heuristic_.factCost(f));
    return h;
  }
  std::string describe() const override { return "in process"; }

 private:
  symbolic::RelaxedHeuristic heuristic_;
};

}  // namespace

std::unique_ptr<HeuristicService> makeLocalHeuristic(const symbolic::GroundTask& task) {
  return std::make_unique<LocalHeuristic>(task);
}

}  // namespace asymov::hybrid
