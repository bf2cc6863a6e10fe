// Heuristic kind names and packed-state validation of the task service wire format.
#include "asymov/symbolic_rpc/task_codec.h"

namespace asymov::symbolic_rpc {

std::string_view heuristicKindName(HeuristicKind kind) {
  switch (kind) {
    case HeuristicKind::kFF:
      return "ff";
    case HeuristicKind::kAdd:
      return "add";
    case HeuristicKind::kMax:
      return "max";
  }
  return "?";
}

StatusOr<HeuristicKind> parseHeuristicKind(std::string_view text) {
  if (text == "ff") return HeuristicKind::kFF;
  if (text == "add") return HeuristicKind::kAdd;
  if (text == "max") return HeuristicKind::kMax;
  return invalidArgument("unknown heuristic '" + std::string(text) + "' (expected ff, add or max)");
}

StatusOr<symbolic::State> stateFromWords(std::span<const std::uint64_t> words, std::size_t num_facts) {
  symbolic::State state(num_facts);
  if (words.size() != state.numWords()) {
    return invalidArgument("state has " + std::to_string(words.size()) + " words, the problem needs " +
                           std::to_string(state.numWords()) + " (" + std::to_string(num_facts) + " facts)");
  }
  if (num_facts % 64 != 0 && !words.empty()) {
    std::uint64_t beyond = ~((std::uint64_t{1} << (num_facts % 64)) - 1);
    if (words.back() & beyond) {
      return invalidArgument("state sets bits beyond the problem's " + std::to_string(num_facts) + " facts");
    }
  }
  std::copy(words.begin(), words.end(), state.words().begin());
  return state;
}

}  // namespace asymov::symbolic_rpc
