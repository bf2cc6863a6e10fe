// PDDL domain/problem parser with semantic checks (undefined names, arity, types, duplicates,
// unsupported requirements). Every error found is reported, each as file:line:col.
#pragma once

#include <string>

#include "asymov/core/diagnostics.h"
#include "pddl_ast.h"

namespace asymov::symbolic::pddl {

// Both return false if any error was reported.
bool parseDomain(const std::string& text, const std::string& file, Domain& out, Diagnostics& diagnostics);
bool parseProblem(const std::string& text, const std::string& file, const Domain& domain, Problem& out,
                  Diagnostics& diagnostics);

// Type helpers over a parsed domain.
class TypeTable {
 public:
  explicit TypeTable(const Domain& d) : domain_(&d) {}
  // `type` or one of its ancestors is `ancestor`.
  bool isSubtype(const std::string& type, const std::string& ancestor) const;
  // Some type of `have` is a subtype of some type of `want`.
  bool satisfies(const std::vector<std::string>& have, const std::vector<std::string>& want) const;
  // Types could share an object (one is a subtype of the other).
  bool compatible(const std::vector<std::string>& a, const std::vector<std::string>& b) const;
  // `types` and all ancestors (deduplicated, "object" included).
  std::vector<std::string> closure(const std::vector<std::string>& types) const;

 private:
  const Domain* domain_;
};

}  // namespace asymov::symbolic::pddl
