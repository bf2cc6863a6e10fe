// S-expression reader for PDDL text: lower-cases names, strips ";" comments, records line/column,
// and reports unbalanced parentheses as diagnostics.
#pragma once

#include <string>
#include <vector>

#include "asymov/core/diagnostics.h"

namespace asymov::symbolic::pddl {

// The PDDL reader's limits (services/symbolic/README.md, "Limits"): lists nest at most this
// deep. Deeper input is refused with a diagnostic at the first '(' beyond it, before any tree is
// built, so everything that recurses over expressions (the parser, the normaliser, DNF, the
// expression destructor) recurses at most this deep.
constexpr std::size_t kMaxNestingDepth = 512;
// At most this many variables in one list (action or predicate parameters, a quantifier's
// variables) and in scope at once (an action's parameters and the quantifiers around a formula):
// the grounder and the validator enumerate them.
constexpr std::size_t kMaxVariables = 256;

struct Sexp {
  bool is_list = false;
  std::string atom;  // lower-case, when !is_list
  std::vector<Sexp> items;
  int line = 0, col = 0;

  bool isAtom() const { return !is_list; }
  bool isAtom(const char* s) const { return !is_list && atom == s; }
  // A list whose first item is the atom `head`.
  bool isListWith(const char* head) const { return is_list && !items.empty() && items[0].isAtom(head); }
};

// Reads every top-level expression of `text`; errors go to `diagnostics` with `file`.
// Returns false if any error was found (reading stops at nesting deeper than kMaxNestingDepth).
bool readSexps(const std::string& text, const std::string& file, Diagnostics& diagnostics,
               std::vector<Sexp>& out);

// Reads a file's whole text; false (and a diagnostic) if it cannot be opened.
bool readFile(const std::string& path, std::string& out, Diagnostics& diagnostics);

std::string toLower(std::string s);
// Re-prints an expression (for messages).
std::string toString(const Sexp& e);

}  // namespace asymov::symbolic::pddl
