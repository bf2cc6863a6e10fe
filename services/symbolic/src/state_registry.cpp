// StateRegistry implementation (linear probing, power-of-two table, load <= 1/2).
#include "state_registry.h"

#include <algorithm>
#include <cstring>

namespace asymov::symbolic {

StateRegistry::StateRegistry(std::size_t words_per_state) : words_(words_per_state) {
  table_.assign(1024, -1);
}

void StateRegistry::grow() {
  std::vector<std::int32_t> t(table_.size() * 2, -1);
  std::size_t mask = t.size() - 1;
  for (std::size_t id = 0; id < size_; ++id) {
    std::size_t i = hashes_[id] & mask;
    while (t[i] >= 0) i = (i + 1) & mask;
    t[i] = static_cast<std::int32_t>(id);
  }
  table_.swap(t);
}

std::pair<std::int32_t, bool> StateRegistry::insert(const State& s) {
  const std::uint64_t* w = s.words().data();
  std::size_t n = s.numWords();
  std::uint64_t h = State::hashWords(w, n);
  std::size_t mask = table_.size() - 1;
  std::size_t i = h & mask;
  while (table_[i] >= 0) {
    std::int32_t id = table_[i];
    if (hashes_[static_cast<std::size_t>(id)] == h &&
        (n == 0 || std::memcmp(words(id), w, n * sizeof(std::uint64_t)) == 0))
      return {id, false};
    i = (i + 1) & mask;
  }
  std::int32_t id = static_cast<std::int32_t>(size_++);
  data_.insert(data_.end(), w, w + n);
  hashes_.push_back(h);
  table_[i] = id;
  if (size_ * 2 > table_.size()) grow();
  return {id, true};
}

void StateRegistry::unpack(std::int32_t id, State& out) const {
  auto& w = out.words();
  w.assign(words(id), words(id) + words_);
}

}  // namespace asymov::symbolic
