// IPC plan file reader: "(action arg ...)" per line, ";" comments, optional "N:" step prefixes.
#include <cctype>

#include "asymov/symbolic/validator.h"
#include "sexpr.h"

namespace asymov::symbolic {

StatusOr<std::vector<std::string>> parsePlanText(const std::string& text, const std::string& name,
                                                 Diagnostics& diagnostics) {
  std::vector<std::string> steps;
  std::size_t before = diagnostics.size();
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (auto c = line.find(';'); c != std::string::npos) line.erase(c);
    std::size_t b = 0;
    while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    std::size_t e = line.size();
    while (e > b && std::isspace(static_cast<unsigned char>(line[e - 1]))) --e;
    if (b == e) {
      if (end == text.size()) break;
      continue;
    }
    std::string body = line.substr(b, e - b);
    // Optional "0: " / "0.000: " prefix and " [1]" duration suffix.
    std::size_t open = body.find('(');
    if (open != std::string::npos && open > 0) {
      bool prefix_ok = body.find(':') != std::string::npos && body.find(':') < open;
      if (prefix_ok) body = body.substr(open);
    }
    std::size_t close = body.rfind(')');
    if (close != std::string::npos && close + 1 < body.size() && body[close + 1] == ' ' &&
        body.find('[', close) != std::string::npos)
      body = body.substr(0, close + 1);
    int col = static_cast<int>(b) + 1;
    if (body.front() != '(' || body.back() != ')') {
      diagnostics.error(name, line_no, col, "expected a plan step like (action arg ...), got '" + body + "'");
    } else if (body.find('(', 1) != std::string::npos || body.find(')') != body.size() - 1) {
      diagnostics.error(name, line_no, col, "nested parentheses in plan step '" + body + "'");
    } else {
      std::string inner = body.substr(1, body.size() - 2);
      std::string norm = "(";
      std::size_t k = 0;
      bool first = true;
      while (k < inner.size()) {
        while (k < inner.size() && std::isspace(static_cast<unsigned char>(inner[k]))) ++k;
        std::size_t s = k;
        while (k < inner.size() && !std::isspace(static_cast<unsigned char>(inner[k]))) ++k;
        if (k > s) {
          if (!first) norm += ' ';
          norm += pddl::toLower(inner.substr(s, k - s));
          first = false;
        }
      }
      if (first)
        diagnostics.error(name, line_no, col, "empty plan step '()'");
      else
        steps.push_back(norm + ")");
    }
    if (end == text.size()) break;
  }
  if (diagnostics.size() != before) return invalidArgument("errors in plan file " + name);
  return steps;
}

StatusOr<std::vector<std::string>> parsePlanFile(const std::string& path, Diagnostics& diagnostics) {
  std::string text;
  if (!pddl::readFile(path, text, diagnostics)) return invalidArgument("cannot read plan file " + path);
  return parsePlanText(text, path, diagnostics);
}

}  // namespace asymov::symbolic
