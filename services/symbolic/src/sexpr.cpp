// S-expression reader implementation.
#include "sexpr.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace asymov::symbolic::pddl {

std::string toLower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string toString(const Sexp& e) {
  if (!e.is_list) return e.atom;
  std::string s = "(";
  for (std::size_t i = 0; i < e.items.size(); ++i) {
    if (i) s += ' ';
    s += toString(e.items[i]);
  }
  return s + ")";
}

bool readFile(const std::string& path, std::string& out, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error(path, 0, 0, "cannot open file");
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

bool readSexps(const std::string& text, const std::string& file, Diagnostics& diagnostics,
               std::vector<Sexp>& out) {
  std::size_t errors_before = diagnostics.size();
  std::vector<Sexp> stack;  // open lists
  int line = 1, col = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto emit = [&](Sexp e) {
    if (stack.empty())
      out.push_back(std::move(e));
    else
      stack.back().items.push_back(std::move(e));
  };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      col = 1;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      ++col;
      continue;
    }
    if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '(') {
      if (stack.size() >= kMaxNestingDepth) {
        diagnostics.error(file, line, col,
                          "expressions nest deeper than " + std::to_string(kMaxNestingDepth) +
                              " levels (the PDDL reader's limit)");
        out.clear();
        return false;
      }
      Sexp e;
      e.is_list = true;
      e.line = line;
      e.col = col;
      stack.push_back(std::move(e));
      ++i;
      ++col;
      continue;
    }
    if (c == ')') {
      if (stack.empty()) {
        diagnostics.error(file, line, col, "unbalanced parentheses: unexpected ')'");
      } else {
        Sexp e = std::move(stack.back());
        stack.pop_back();
        emit(std::move(e));
      }
      ++i;
      ++col;
      continue;
    }
    Sexp e;
    e.line = line;
    e.col = col;
    std::size_t start = i;
    while (i < n && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' && text[i] != ')' &&
           text[i] != ';')
      ++i;
    e.atom = toLower(text.substr(start, i - start));
    col += static_cast<int>(i - start);
    emit(std::move(e));
  }
  while (!stack.empty()) {
    diagnostics.error(file, stack.back().line, stack.back().col,
                      "unbalanced parentheses: '(' is never closed");
    Sexp e = std::move(stack.back());
    stack.pop_back();
    emit(std::move(e));
  }
  return diagnostics.size() == errors_before;
}

}  // namespace asymov::symbolic::pddl
