// Robot portfolio: the team search and each robot alone, taking turns counted in validations.
#include "asymov/hybrid/robot_portfolio.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

namespace asymov::hybrid {

namespace {

// The work of `add` counted into `into` (the figures that are counts, not states).
void addWork(SearchStats& into, const SearchStats& add) {
  into.expansions += add.expansions;
  into.generated += add.generated;
  into.evaluations += add.evaluations;
  into.validations += add.validations;
  into.geometric_failures += add.geometric_failures;
  into.back_propagations += add.back_propagations;
  into.backprop_successes += add.backprop_successes;
  into.learning_actions += add.learning_actions;
  into.nogoods += add.nogoods;
  into.dangling_goals += add.dangling_goals;
  into.repaired_approaches += add.repaired_approaches;
  into.regrasped_approaches += add.regrasped_approaches;
  into.corridor_searches += add.corridor_searches;
  into.deferred += add.deferred;
  into.pruned_forks_under += add.pruned_forks_under;
  into.relay_backprops += add.relay_backprops;
}

struct Member {
  std::string robot;  // empty: the team
  std::unique_ptr<HybridSearch> search;
  std::optional<SearchOutcome> outcome;  // once it ended
};

}  // namespace

PortfolioOutcome searchWithRobotPortfolio(WorldModel& model, const SearchSettings& settings,
                                          const PortfolioSettings& portfolio, const Deadline& deadline,
                                          const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> robots;
  for (const auto& [name, body] : model.binding().bodies()) {
    if (body.kind == SymbolicBody::Kind::kRobot) robots.push_back(name);
  }
  PortfolioOutcome result;
  result.how = "team";
  if (!portfolio.enabled || robots.size() < 2 || !settings.only_robots.empty()) {
    result.outcome = hybridSearch(model, settings, deadline, progress);
    return result;
  }
  std::vector<Member> members;
  members.reserve(robots.size() + 1);  // `team` and `finish` hold references into it
  // Progress counts the work of every search (each reports its own).
  auto progressOf = [&members, &progress](std::size_t self) -> ProgressFn {
    if (!progress) return {};
    return [&members, &progress, self](const SearchStats& stats, std::size_t frontier) {
      SearchStats total = stats;
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (i != self && members[i].search) addWork(total, members[i].search->stats());
      }
      progress(total, frontier);
    };
  };
  members.push_back(
      {"", std::make_unique<HybridSearch>(model, settings, deadline, progressOf(0)), std::nullopt});
  Member& team = members.front();
  team.outcome = team.search->run(portfolio.team_first_expansions, portfolio.team_first_validations);
  // Ended: solved, unsolvable symbolically (a robot alone has fewer actions still), out of time; or
  // failed geometrically, where a robot alone may still succeed (the others out of its way).
  auto worthTurns = [&](const std::optional<SearchOutcome>& o) {
    return !o || (o->status.code() == StatusCode::kFailedPrecondition && !deadline.expired());
  };
  if (!worthTurns(team.outcome)) {
    result.outcome = std::move(*team.outcome);
    return result;
  }
  const std::string after = team.outcome
                                ? std::string("failed geometrically")
                                : "ran " + std::to_string(team.search->stats().expansions) + " expansions";
  for (const auto& robot : robots) {
    SearchSettings alone = settings;
    alone.only_robots = {robot};
    members.push_back({robot,
                       std::make_unique<HybridSearch>(model, alone, deadline, progressOf(members.size())),
                       std::nullopt});
  }
  auto finish = [&](Member& winner) {
    result.outcome = std::move(*winner.outcome);
    SearchStats total = result.outcome.stats;
    for (const auto& m : members) {
      if (&m != &winner) addWork(total, m.search->stats());
    }
    total.roadmap_nodes = model.totalNodes();
    total.roadmaps = model.roadmapCount();
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.outcome.stats = total;
  };
  std::uint64_t slice = std::max<std::uint64_t>(1, portfolio.first_slice);
  int rounds = 0;
  while (!deadline.expired()) {
    ++rounds;
    std::uint64_t used = 0;  // validations the robots alone made this round
    for (std::size_t i = 1; i < members.size() && !deadline.expired(); ++i) {
      Member& m = members[i];
      if (m.outcome) continue;
      const std::uint64_t before = m.search->stats().validations;
      m.outcome = m.search->run(0, slice);
      used += m.search->stats().validations - before;
      if (m.outcome && m.outcome->status.isOk()) {
        finish(m);
        result.how =
            m.robot + " alone (after the team search " + after + "; round " + std::to_string(rounds) + ")";
        return result;
      }
    }
    if (!team.outcome && !deadline.expired()) {
      team.outcome = team.search->run(0, std::max(slice, used));
      if (team.outcome && team.outcome->status.isOk()) {
        finish(team);
        result.how = "team (after " + std::to_string(rounds) + " round(s) of turns with each robot alone)";
        return result;
      }
    }
    if (std::all_of(members.begin(), members.end(), [](const Member& m) { return m.outcome.has_value(); }))
      break;
    slice = std::min(portfolio.max_slice, slice * 2);
  }
  // No plan. The team's verdict is the one to give when it has one (a robot alone sees less); else
  // the time ran out. Either way, what each search did.
  std::string turns = "team search " + std::to_string(team.search->stats().expansions) + " expansions";
  for (std::size_t i = 1; i < members.size(); ++i) {
    const Member& m = members[i];
    turns += (i == 1 ? "; alone: " : ", ") + m.robot + " " + std::to_string(m.search->stats().expansions) +
             (m.outcome ? " (ended)" : "");
  }
  if (!team.outcome) {
    team.outcome.emplace();
    team.outcome->status = deadlineStatus(deadline);
    team.outcome->stats = team.search->stats();
  }
  finish(team);
  result.how = turns;
  const Status& status = result.outcome.status;
  result.outcome.status = Status(status.code(), status.message() + " (" + turns + ")");
  return result;
}

}  // namespace asymov::hybrid
