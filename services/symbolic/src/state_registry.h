// StateRegistry: packed storage of distinct states (contiguous words) with an open-addressing hash
// table, giving each state a dense id (Fast Downward's StateRegistry).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "asymov/symbolic/state.h"

namespace asymov::symbolic {

class StateRegistry {
 public:
  explicit StateRegistry(std::size_t words_per_state);
  // Id of the state and whether it was new.
  std::pair<std::int32_t, bool> insert(const State& s);
  const std::uint64_t* words(std::int32_t id) const {
    return data_.data() + static_cast<std::size_t>(id) * words_;
  }
  void unpack(std::int32_t id, State& out) const;
  std::size_t size() const { return size_; }
  std::size_t bytes() const { return data_.capacity() * 8 + table_.capacity() * 4; }

 private:
  void grow();
  std::size_t words_;
  std::size_t size_ = 0;
  std::vector<std::uint64_t> data_;
  std::vector<std::int32_t> table_;  // -1 = empty
  std::vector<std::uint64_t> hashes_;
};

}  // namespace asymov::symbolic
