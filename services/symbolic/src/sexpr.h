// S-expression reader for PDDL text: lower-cases names, strips ";" comments, records line/column,
// and reports unbalanced parentheses as diagnostics.
#pragma once

#include <string>
#include <vector>

#include "asymov/core/diagnostics.h"

namespace asymov::symbolic::pddl {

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
// Returns false if any error was found.
bool readSexps(const std::string& text, const std::string& file, Diagnostics& diagnostics,
               std::vector<Sexp>& out);

// Reads a file's whole text; false (and a diagnostic) if it cannot be opened.
bool readFile(const std::string& path, std::string& out, Diagnostics& diagnostics);

std::string toLower(std::string s);
// Re-prints an expression (for messages).
std::string toString(const Sexp& e);

}  // namespace asymov::symbolic::pddl
