// Diagnostics: input errors collected all at once, each as "file:line:col: message".
#pragma once

#include <string>
#include <vector>

namespace asymov {

struct Diagnostic {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string message;
  // "file:line:col: message" (col omitted when 0, line too).
  std::string toString() const;
};

class Diagnostics {
 public:
  void error(std::string file, int line, int column, std::string message) {
    items_.push_back({std::move(file), line, column, std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  void append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  }
  // All diagnostics, one per line.
  std::string toString() const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace asymov
