// ActionMeaning: the geometric role of a ground action, read from how it changes `on` facts
// (aSyMov §2.2–§3): one body changing position within one roadmap type is a motion (general_motion
// link); two bodies merging into their composition is a grasp, the reverse an ungrasp (roadmap_switch
// links); no `on` change at all is a purely symbolic action (open-door, take-key).
#pragma once

#include <string>
#include <vector>

#include "asymov/hybrid/domain_binding.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

struct ActionMeaning {
  enum class Kind { kMotion, kCompose, kDecompose, kSymbolic, kUnsupported };
  Kind kind = Kind::kSymbolic;
  // Motion: `body` from `from` to `to`. Compose: `robot` at `from` + `object` at `object_position`
  // -> `body` (composed) at `to`. Decompose: `body` at `from` -> `object` at `object_position` +
  // `robot` at `to`.
  std::string body, robot, object;
  std::string from, to, object_position;
  std::string why_unsupported;
};

std::string_view actionKindName(ActionMeaning::Kind kind);

// Classifies every ground action of the task once.
std::vector<ActionMeaning> classifyActions(const symbolic::GroundTask& task, const DomainBinding& binding);

}  // namespace asymov::hybrid
