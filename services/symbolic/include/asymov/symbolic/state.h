// State: a packed bitset over the fluent facts of a ground task (one bit per FactId).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace asymov::symbolic {

using FactId = std::int32_t;
using ActionId = std::int32_t;

class State {
 public:
  State() = default;
  explicit State(std::size_t num_facts) : words_((num_facts + 63) / 64, 0) {}

  bool test(FactId f) const { return (words_[static_cast<std::size_t>(f) >> 6] >> (f & 63)) & 1U; }
  void set(FactId f) { words_[static_cast<std::size_t>(f) >> 6] |= std::uint64_t{1} << (f & 63); }
  void reset(FactId f) { words_[static_cast<std::size_t>(f) >> 6] &= ~(std::uint64_t{1} << (f & 63)); }
  // All of `facts` are set.
  bool testAll(const std::vector<FactId>& facts) const {
    for (FactId f : facts)
      if (!test(f)) return false;
    return true;
  }
  // None of `facts` is set.
  bool testNone(const std::vector<FactId>& facts) const {
    for (FactId f : facts)
      if (test(f)) return false;
    return true;
  }
  std::size_t count() const {
    std::size_t n = 0;
    for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  // Calls fn(FactId) for every set fact, in increasing order, over the first `fact_words` words
  // (a task with numeric fluents stores their values after the fact bits: GroundTask::factWords()).
  template <typename Fn>
  void forEachTrue(Fn&& fn, std::size_t fact_words = static_cast<std::size_t>(-1)) const {
    const std::size_t n = fact_words < words_.size() ? fact_words : words_.size();
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t w = words_[i];
      while (w) {
        fn(static_cast<FactId>(i * 64 + static_cast<std::size_t>(std::countr_zero(w))));
        w &= w - 1;
      }
    }
  }
  std::size_t hash() const { return hashWords(words_.data(), words_.size()); }
  bool operator==(const State& o) const { return words_ == o.words_; }
  bool operator!=(const State& o) const { return !(*this == o); }

  const std::vector<std::uint64_t>& words() const { return words_; }
  std::vector<std::uint64_t>& words() { return words_; }
  std::size_t numWords() const { return words_.size(); }

  // The hash used for states everywhere (a 64-bit mix of the words).
  static std::size_t hashWords(const std::uint64_t* w, std::size_t n) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ n;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t k = w[i] * 0xbf58476d1ce4e5b9ULL;
      k ^= k >> 31;
      h = (h ^ k) * 0x94d049bb133111ebULL;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }

 private:
  std::vector<std::uint64_t> words_;
};

struct StateHash {
  std::size_t operator()(const State& s) const { return s.hash(); }
};

}  // namespace asymov::symbolic
