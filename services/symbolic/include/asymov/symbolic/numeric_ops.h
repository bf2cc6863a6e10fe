// The operators of PDDL 2.1 numeric fluents, shared by the parsed syntax (src/pddl_ast.h) and the
// ground task (task.h).
#pragma once

#include <cstdint>

namespace asymov::symbolic {

// Comparisons (kNe only arises from negating an "=").
enum class NumericComparator : std::uint8_t { kLt, kLe, kEq, kGe, kGt, kNe };
// Numeric effects.
enum class NumericAssign : std::uint8_t { kAssign, kIncrease, kDecrease, kScaleUp, kScaleDown };

const char* comparatorName(NumericComparator c);  // "<", ..., "!="
NumericComparator negate(NumericComparator c);    // not (a < b) == (a >= b)
const char* assignName(NumericAssign a);          // "assign", "increase", ...

}  // namespace asymov::symbolic
