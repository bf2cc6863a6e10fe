// Wire helpers of the task service (idl/task.idl): CDR encoding of the payload types into RPC
// Bytes and back, packed-state <-> word conversions, heuristic kind names, and the method names.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/symbolic/state.h"
#include "asymov/transport/cdr_codec.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::symbolic_rpc {

// RPC method names served by asymov-task-worker (role kTaskRole).
inline constexpr const char* kMethodLoad = "load";
inline constexpr const char* kMethodEvaluate = "evaluate";
inline constexpr const char* kMethodApplicable = "applicable";
inline constexpr const char* kMethodSuccessor = "successor";
inline constexpr const char* kMethodGoal = "goal";
inline constexpr const char* kMethodUnload = "unload";
inline constexpr const char* kTaskRole = "task";

enum class HeuristicKind { kFF, kAdd, kMax };
// "ff" | "add" | "max".
std::string_view heuristicKindName(HeuristicKind kind);
StatusOr<HeuristicKind> parseHeuristicKind(std::string_view text);

// CDR encoding of the payload types (shared with every DDS service).
using transport::decodeMessage;
using transport::encodeMessage;

// A state from `words` (which must be `words_per_state` long, with no bit set at or beyond
// `num_facts`); INVALID_ARGUMENT otherwise.
// A task with numeric fluents has `num_numeric` words of values after the fact bits.
StatusOr<symbolic::State> stateFromWords(std::span<const std::uint64_t> words, std::size_t num_facts,
                                         std::size_t num_numeric = 0);
inline std::vector<std::uint64_t> wordsOf(const symbolic::State& s) { return s.words(); }

}  // namespace asymov::symbolic_rpc
