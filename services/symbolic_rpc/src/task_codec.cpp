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

StatusOr<symbolic::State> stateFromWords(std::span<const std::uint64_t> words, std::size_t num_facts,
                                         std::size_t num_numeric) {
  const std::size_t fact_words = (num_facts + 63) / 64;
  if (words.size() != fact_words + num_numeric) {
    return invalidArgument(
        "state has " + std::to_string(words.size()) + " words, the problem needs " +
        std::to_string(fact_words + num_numeric) + " (" + std::to_string(num_facts) + " facts" +
        (num_numeric ? ", " + std::to_string(num_numeric) + " numeric variables" : "") + ")");
  }
  if (num_facts % 64 != 0 && fact_words > 0) {
    std::uint64_t beyond = ~((std::uint64_t{1} << (num_facts % 64)) - 1);
    if (words[fact_words - 1] & beyond) {
      return invalidArgument("state sets bits beyond the problem's " + std::to_string(num_facts) + " facts");
    }
  }
  symbolic::State state;
  state.words().assign(words.begin(), words.end());
  return state;
}

}  // namespace asymov::symbolic_rpc
