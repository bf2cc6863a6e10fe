// The geometric role of a ground action, read from how it changes `on` facts (aSyMov §2.2–§3): one
// body changing position is a motion (general_motion link); two bodies merging into their
// composition is a compose (a grasp), the reverse a decompose (an ungrasp) (roadmap_switch links); no
// `on` change at all is a purely symbolic action (open-door, take-key). The planner
// (asymov::hybrid::classifyActions) and the independent plan validator (asymov::plan) both classify
// actions with this one function.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/symbolic/task.h"

namespace asymov::symbolic {

// A composed symbolic robot (compose ROBOT OBJECT NAME): the robot holding the object.
struct Composition {
  std::string name, robot, object;
};

struct OnEffectRole {
  enum class Kind { kMotion, kCompose, kDecompose, kSymbolic, kUnsupported };
  Kind kind = Kind::kSymbolic;
  // Motion: `body` from `from` to `to`. Compose: `robot` at `from` + `object` at `object_position`
  // -> `body` (composed) at `to`. Decompose: `body` at `from` -> `object` at `object_position` +
  // `robot` at `to`.
  std::string body, robot, object;
  std::string from, to, object_position;
  std::string why_unsupported;
};

std::string_view onEffectKindName(OnEffectRole::Kind kind);

// nullptr when `name` is no composition.
using CompositionLookup = std::function<const Composition*(const std::string& name)>;

OnEffectRole classifyOnEffects(const GroundTask& task, const GroundAction& action,
                               std::string_view on_predicate, const CompositionLookup& composition);

// The compositions a problem declares: its static (compose ROBOT OBJECT NAME) facts, by NAME.
std::map<std::string, Composition> declaredCompositions(const GroundTask& task);

}  // namespace asymov::symbolic
